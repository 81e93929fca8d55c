// SPDX-License-Identifier: MIT
// Reading the scene file's "camera" object (see CameraReader.h).

#include "scene/loader/CameraReader.h"

#include <string>
#include <utility>

#include <glm/geometric.hpp>

namespace shadelab::scene::loader {

namespace {

// An up vector worth suggesting: the first of y, -z and x that is not parallel to the view.
std::string suggestedUp(const glm::vec3& view) {
    const std::pair<glm::vec3, const char*> candidates[] = {
        {{0, 1, 0}, "[0, 1, 0]"}, {{0, 0, -1}, "[0, 0, -1]"}, {{1, 0, 0}, "[1, 0, 0]"}};
    for (const auto& [up, text] : candidates) {
        if (glm::length(glm::cross(up, view)) > 0.5f) {
            return text;
        }
    }
    return "[1, 0, 0]";
}

// In double: target - eye of two floats near the float limit overflows in float, and its
// normalised form would be zero, which reads as "parallel" and misleads. (Whether the camera's
// float matrices are finite is checked when rendering, FiniteCheck.h.)
glm::vec3 viewDirection(const CameraDesc& desc) {
    return glm::vec3(glm::normalize(glm::dvec3(desc.target) - glm::dvec3(desc.eye)));
}

} // namespace

void readCamera(const Validator& check, const Node& node, Scene& scene) {
    check.requireObject(node, "an object with the camera's \"eye\" and \"target\"");
    check.checkKeys(node, {"eye", "target", "up", "fovY", "near", "far"}, " in the camera");
    CameraDesc desc;
    desc.eye =
        check.vec3(check.require(node, "eye", "add \"eye\": [x, y, z], where the camera is"));
    const Node target =
        check.require(node, "target", "add \"target\": [x, y, z], the point it looks at");
    desc.target = check.vec3(target);
    if (desc.target == desc.eye) {
        check.fail(target, "must differ from eye; move the target or the eye");
    }
    if (check.has(node, "up")) {
        const Node up = check.member(node, "up");
        desc.up = check.nonZeroVec3(up, "up");
        const glm::vec3 view = viewDirection(desc);
        if (glm::length(glm::cross(glm::normalize(desc.up), view)) < 1e-6f) {
            check.fail(up,
                       "is parallel to the viewing direction (target - eye); choose an up vector "
                       "that is not, e.g. " +
                           suggestedUp(view));
        }
    } else {
        const glm::vec3 view = viewDirection(desc);
        if (glm::length(glm::cross(desc.up, view)) < 1e-6f) {
            check.fail(target,
                       "the default up [0, 1, 0] is parallel to the viewing direction; add an "
                       "\"up\" vector to the camera, e.g. " +
                           suggestedUp(view));
        }
    }
    if (check.has(node, "fovY")) {
        const Node fov = check.member(node, "fovY");
        desc.fovYDegrees = check.toFloat(fov);
        if (!(desc.fovYDegrees > 0.0f && desc.fovYDegrees < 180.0f)) {
            check.fail(fov, "must be strictly between 0 and 180 degrees, got " +
                                formatNumber(fov.value.get<double>()));
        }
    }
    if (check.has(node, "near")) {
        const Node nearNode = check.member(node, "near");
        desc.near = check.toFloat(nearNode);
        if (!(desc.near > 0.0f)) {
            check.fail(nearNode, "must be > 0, got " + formatNumber(nearNode.value.get<double>()));
        }
    }
    if (check.has(node, "far")) {
        desc.far = check.toFloat(check.member(node, "far"));
    }
    if (!(desc.far > desc.near)) {
        if (check.has(node, "far")) {
            check.fail(check.member(node, "far"), "must be greater than near (" +
                                                      formatNumber(desc.near) + "), got " +
                                                      formatNumber(desc.far));
        }
        check.fail(check.member(node, "near"), "must be less than far (default " +
                                                   formatNumber(desc.far) + "), got " +
                                                   formatNumber(desc.near) + "; set \"far\" too");
    }
    scene.camera.setDesc(desc);
    scene.camera.setAspectRatio(scene.size.aspectRatio());
}

} // namespace shadelab::scene::loader
