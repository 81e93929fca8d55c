// Reading an object's transform steps (see TransformReader.h).

#include "scene/loader/TransformReader.h"

#include <string>
#include <vector>

namespace shadelab::scene::loader {

Transform readTransform(const Validator& check, const Node& node) {
    check.requireArray(node, "a list of transform steps, e.g. [{\"translate\": [1, 0, 0]}]");
    const std::vector<std::string> stepKeys{"translate", "scale", "rotate", "spin"};
    Transform transform;
    for (std::size_t i = 0; i < node.value.size(); ++i) {
        const Node step = check.element(node, i);
        check.requireObject(step, "a transform step: {\"translate\": ...}, {\"scale\": ...}, "
                                  "{\"rotate\": ...} or {\"spin\": ...}");
        check.checkKeys(step, stepKeys, " in a transform step");
        if (step.value.size() != 1) {
            check.fail(step,
                       "a transform step must have exactly one key (translate, scale, rotate or "
                       "spin), this one has " +
                           std::to_string(step.value.size()) +
                           "; write each step as its own object");
        }
        const std::string kind = step.value.begin().key();
        const Node arg = check.member(step, kind);
        if (kind == "translate") {
            transform.then<Translate>(check.vec3(arg));
        } else if (kind == "scale") {
            glm::vec3 factors;
            if (arg.value.is_number()) {
                factors = glm::vec3(check.toFloat(arg));
                if (factors.x == 0.0f) {
                    check.fail(arg,
                               "a scale factor must not be 0; use 1 to leave an axis unscaled");
                }
            } else {
                if (!arg.value.is_array() || arg.value.size() != 3) {
                    check.wrongType(arg, "a number or an array of 3 numbers [sx, sy, sz]");
                }
                for (int c = 0; c < 3; ++c) {
                    const Node f = check.element(arg, static_cast<std::size_t>(c));
                    factors[c] = check.toFloat(f);
                    if (factors[c] == 0.0f) {
                        check.fail(f,
                                   "a scale factor must not be 0; use 1 to leave an axis unscaled");
                    }
                }
            }
            transform.then<Scale>(factors);
        } else {
            const bool isSpin = kind == "spin";
            const std::string angleKey = isSpin ? "degreesPerSecond" : "degrees";
            check.requireObject(arg, "an object {\"axis\": [x, y, z], \"" + angleKey + "\": a}");
            check.checkKeys(arg, {"axis", angleKey}, " in a " + kind + " step");
            const glm::vec3 axis = check.nonZeroVec3(
                check.require(arg, "axis", "add \"axis\": [x, y, z]"), "the axis");
            const float angle =
                check.toFloat(check.require(arg, angleKey, "add \"" + angleKey + "\": a number"));
            if (isSpin) {
                transform.then<Spin>(axis, angle);
            } else {
                transform.then<Rotate>(axis, angle);
            }
        }
    }
    return transform;
}

} // namespace shadelab::scene::loader
