// SPDX-License-Identifier: MIT
// Reading an object's transform steps (see TransformReader.h).

#include "scene/loader/TransformReader.h"

#include <memory>
#include <string>
#include <vector>

namespace shadelab::scene::loader {
namespace {

// {"points": [[x, y, z], ...], "period": p, "loop": true, "align": false}
std::unique_ptr<FollowBezier> readBezier(const Validator& check, const Node& arg) {
    check.requireObject(arg, "an object {\"points\": [[x, y, z], ...], \"period\": seconds}");
    check.checkKeys(arg, {"points", "period", "loop", "align"}, " in a bezier step");
    const Node points = check.require(
        arg, "points", "add \"points\": a list of 3n + 1 control points [x, y, z], n >= 1");
    check.requireArray(points, "a list of 3n + 1 control points [x, y, z]");
    const std::size_t count = points.value.size();
    if (count < 4 || (count - 1) % 3 != 0) {
        const std::size_t below = count < 4 ? 4 : count - (count - 1) % 3;
        check.fail(points,
                   "a bezier path needs 3n + 1 control points (4, 7, 10, ...), this one has " +
                       std::to_string(count) + "; " +
                       (count < 4 ? "add points to make 4"
                                  : "use " + std::to_string(below) + " or " +
                                        std::to_string(below + 3) + " points"));
    }
    std::vector<glm::dvec3> controlPoints;
    for (std::size_t i = 0; i < count; ++i) {
        controlPoints.emplace_back(check.vec3(check.element(points, i)));
    }
    const double period = check.ranged(
        check.require(arg, "period", "add \"period\": the seconds one pass takes, > 0"), 0.0, true,
        unbounded);
    auto flag = [&](const char* key, bool fallback) {
        if (!check.has(arg, key)) {
            return fallback;
        }
        const Node value = check.member(arg, key);
        if (!value.value.is_boolean()) {
            check.wrongType(value, "true or false");
        }
        return value.value.get<bool>();
    };
    const bool loop = flag("loop", true);
    const bool align = flag("align", false);
    return std::make_unique<FollowBezier>(BezierPath(std::move(controlPoints), period, loop),
                                          align);
}

} // namespace

Transform readTransform(const Validator& check, const Node& node) {
    check.requireArray(node, "a list of transform steps, e.g. [{\"translate\": [1, 0, 0]}]");
    const std::vector<std::string> stepKeys{"translate", "scale", "rotate", "spin", "bezier"};
    Transform transform;
    for (std::size_t i = 0; i < node.value.size(); ++i) {
        const Node step = check.element(node, i);
        check.requireObject(step, "a transform step: {\"translate\": ...}, {\"scale\": ...}, "
                                  "{\"rotate\": ...}, {\"spin\": ...} or {\"bezier\": ...}");
        check.checkKeys(step, stepKeys, " in a transform step");
        if (step.value.size() != 1) {
            check.fail(step,
                       "a transform step must have exactly one key (translate, scale, rotate, "
                       "spin or bezier), this one has " +
                           std::to_string(step.value.size()) +
                           "; write each step as its own object");
        }
        const std::string kind = step.value.begin().key();
        const Node arg = check.member(step, kind);
        if (kind == "bezier") {
            transform.add(readBezier(check, arg));
        } else if (kind == "translate") {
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
