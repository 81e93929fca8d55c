// SPDX-License-Identifier: MIT
// Light markers and light dragging in the viewer (see LightEditor.h).

#include "viewer/LightEditor.h"

#include <cmath>
#include <memory>

#include <glm/ext/matrix_projection.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "scene/SceneEdits.h"

namespace shadelab::viewer {
namespace {

bool hasPlace(const scene::Light& light) {
    return light.type == scene::LightType::Point || light.type == scene::LightType::Spot;
}

glm::vec4 viewport(scene::ImageSize size) {
    return {0.0f, 0.0f, static_cast<float>(size.width), static_cast<float>(size.height)};
}

// One square of 2 * half + 1 pixels round pixel coordinates (x, y), as two counter-clockwise
// triangles in normalised device coordinates.
void addSquare(std::vector<glm::vec3>& out, scene::ImageSize size, double x, double y, int half) {
    const auto ndc = [size](double px, double py) {
        return glm::vec3(static_cast<float>(2.0 * px / size.width - 1.0),
                         static_cast<float>(1.0 - 2.0 * py / size.height), 0.0f);
    };
    // Whole pixels: the square covers the marker's pixel and `half` on each side.
    const double left = std::floor(x) - half, right = std::floor(x) + half + 1;
    const double top = std::floor(y) - half, bottom = std::floor(y) + half + 1;
    const glm::vec3 a = ndc(left, bottom), b = ndc(right, bottom), c = ndc(right, top),
                    d = ndc(left, top);
    out.insert(out.end(), {a, b, c, a, c, d});
}

} // namespace

std::optional<LightEditor::Projected>
LightEditor::project(const scene::Scene& scene, scene::ImageSize size, std::size_t light) {
    const std::vector<scene::Light>& lights = scene.lights.lights();
    if (light >= lights.size() || !hasPlace(lights[light])) {
        return std::nullopt;
    }
    const scene::CameraState& camera = scene.camera.state();
    const glm::vec4 clip =
        camera.projection * camera.view * glm::vec4(lights[light].position, 1.0f);
    if (clip.w <= 0.0f) {
        return std::nullopt; // behind the eye
    }
    const glm::vec3 window =
        glm::project(lights[light].position, camera.view, camera.projection, viewport(size));
    // GL's window y grows upwards; pixel rows grow downwards.
    return Projected{window.x, size.height - static_cast<double>(window.y), window.z};
}

bool LightEditor::grab(const scene::Scene& scene, scene::ImageSize size, double x, double y) {
    if (!markers_) {
        return false; // an unseen marker cannot be taken hold of
    }
    std::optional<Drag> best;
    double bestDistance = grabRadiusPixels * grabRadiusPixels;
    for (std::size_t i = 0; i < scene.lights.lights().size(); ++i) {
        const std::optional<Projected> p = project(scene, size, i);
        if (!p) {
            continue;
        }
        const double dx = p->x - x, dy = p->y - y;
        if (dx * dx + dy * dy <= bestDistance) {
            bestDistance = dx * dx + dy * dy;
            best = Drag{i, dx, dy, p->depth};
        }
    }
    if (best) {
        selected_ = static_cast<int>(best->light);
    }
    drag_ = best;
    return best.has_value();
}

void LightEditor::dragTo(scene::Scene& scene, scene::ImageSize size, double timeSeconds, double x,
                         double y) {
    if (!drag_ || drag_->light >= scene.lights.lights().size()) {
        return;
    }
    // A constant window depth is a plane perpendicular to the view axis: the plane through
    // the light that faces the camera. The grab's offset keeps the light where it was under
    // the cursor, so it does not jump to the cursor's tip.
    const scene::CameraState& camera = scene.camera.state();
    const glm::vec3 window(static_cast<float>(x + drag_->offsetX),
                           static_cast<float>(size.height - (y + drag_->offsetY)),
                           static_cast<float>(drag_->depth));
    const glm::vec3 world = glm::unProject(window, camera.view, camera.projection, viewport(size));
    scene::moveLight(scene, timeSeconds, drag_->light, world);
}

void LightEditor::drawMarkers(const scene::Scene& scene, scene::ImageSize size) {
    if (!markers_ || size.width <= 0 || size.height <= 0) {
        return;
    }
    std::vector<glm::vec3> outline, plain, chosen;
    for (std::size_t i = 0; i < scene.lights.lights().size(); ++i) {
        const std::optional<Projected> p = project(scene, size, i);
        if (!p || p->depth < 0.0 || p->depth > 1.0) {
            continue; // behind the eye or past the far plane
        }
        const bool isSelected = static_cast<int>(i) == selected_;
        const int half = isSelected ? selectedMarkerHalfPixels : markerHalfPixels;
        // A dark pixel of border, so a marker shows on a white wall as on the night sky.
        addSquare(outline, size, p->x, p->y, half + 1);
        addSquare(isSelected ? chosen : plain, size, p->x, p->y, half);
    }
    if (outline.empty()) {
        return;
    }
    if (!overlay_) {
        overlay_ = std::make_unique<render::OverlayPass>();
    }
    const glm::mat4 identity(1.0f);
    overlay_->drawTriangles(outline, identity, glm::vec3(0.05f));
    overlay_->drawTriangles(plain, identity, markerColor);
    overlay_->drawTriangles(chosen, identity, selectedMarkerColor);
}

} // namespace shadelab::viewer
