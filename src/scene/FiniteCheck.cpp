// SPDX-License-Identifier: MIT
// Refusing a frame whose maths is not finite (see FiniteCheck.h).

#include "scene/FiniteCheck.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "scene/SceneLoader.h"
#include "scene/Text.h"

namespace shadelab::scene {
namespace {

template <int C, int R> bool isFinite(const glm::mat<C, R, float>& m) {
    for (int c = 0; c < C; ++c) {
        for (int r = 0; r < R; ++r) {
            if (!std::isfinite(m[c][r])) {
                return false;
            }
        }
    }
    return true;
}

std::string labelOf(const Scene& scene) {
    if (scene.sourceFile) {
        return printableWord(scene.sourceFile->string(), 256);
    }
    return "built-in scene '" + printableWord(scene.name) + "'";
}

std::string number(double value) {
    std::string text = std::to_string(value);
    if (std::abs(value) >= 1e6 || (value != 0 && std::abs(value) < 1e-3)) {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%g", value);
        text = buffer;
    }
    return text;
}

} // namespace

void requireFiniteMatrices(const Scene& scene, ImageSize size, double timeSeconds) {
    const std::string label = labelOf(scene);
    const CameraState camera = computeCameraState(scene.camera.desc(), size.aspectRatio());
    if (!isFinite(camera.view)) {
        throw SceneError(label + ": camera: the view matrix is not finite (eye and target are "
                                 "too far from the origin or too close to each other); move "
                                 "them nearer the origin and further apart");
    }
    if (!isFinite(camera.projection)) {
        throw SceneError(label + ": camera: the projection matrix is not finite; choose near "
                                 "and far closer together, and neither tiny nor huge");
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const glm::mat4 model = object.transform.matrix(timeSeconds);
        if (isFinite(model) && isFinite(normalMatrix(model))) {
            continue;
        }
        std::string where = "objects[" + std::to_string(i) + "]";
        if (!object.name.empty()) {
            where += " ('" + printableWord(object.name) + "')";
        }
        throw SceneError(label + ": " + where + ": the model matrix at t = " + number(timeSeconds) +
                         " s is not finite; use a smaller --time or spin rate, or translate "
                         "and scale values further from the float limits");
    }
}

} // namespace shadelab::scene
