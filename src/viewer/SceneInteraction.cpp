// SPDX-License-Identifier: MIT
#include "viewer/SceneInteraction.h"

#include <cstdio>

#include "scene/SceneEdits.h"

namespace shadelab::viewer {
namespace {

std::string describe(const scene::Scene& scene, int index) {
    const std::string& name = scene.objects[static_cast<std::size_t>(index)].name;
    return (name.empty() ? "an object without a name" : name) + " (object " +
           std::to_string(index) + ")";
}

std::string point(const glm::vec3& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", p.x, p.y, p.z);
    return text;
}

} // namespace

std::optional<render::PickHit> SceneInteraction::pick(scene::Scene& scene, scene::ImageSize size,
                                                      double timeSeconds, int x, int y) {
    if (x < 0 || y < 0 || x >= size.width || y >= size.height) {
        return std::nullopt;
    }
    if (!pick_) {
        pick_ = std::make_unique<render::PickPass>(meshes_);
    }
    // A frame of its own: a click may come after an edit that the last picture did not see.
    pick_->draw(scene, scene::frameOf(scene, size.aspectRatio(), timeSeconds), size);
    return pick_->at(x, y);
}

std::string SceneInteraction::leftClick(scene::Scene& scene, scene::ImageSize size,
                                        double timeSeconds, int x, int y) {
    const std::optional<render::PickHit> hit = pick(scene, size, timeSeconds, x, y);
    selected_ = hit ? hit->index : -1;
    return hit ? "selected " + describe(scene, hit->index) + " at " + point(hit->position)
               : std::string("selected nothing");
}

std::string SceneInteraction::rightClick(scene::Scene& scene, scene::ImageSize size,
                                         double timeSeconds, int x, int y) {
    const std::optional<render::PickHit> hit = pick(scene, size, timeSeconds, x, y);
    if (!hit) {
        return "nothing to plant on there";
    }
    const std::size_t index = scene::plantAt(scene, hit->position, nextPlantSeed_++);
    return "planted " + describe(scene, static_cast<int>(index)) + " at " + point(hit->position);
}

std::string SceneInteraction::deleteSelected(scene::Scene& scene) {
    if (selected_ < 0 || static_cast<std::size_t>(selected_) >= scene.objects.size()) {
        return "nothing selected to delete";
    }
    const std::string what = describe(scene, selected_);
    scene::removeObject(scene, static_cast<std::size_t>(selected_));
    selected_ = -1;
    return "deleted " + what;
}

void SceneInteraction::drawOverlay(const scene::Scene& scene, const scene::Frame& frame) {
    if (selected_ < 0 || static_cast<std::size_t>(selected_) >= scene.objects.size()) {
        return;
    }
    if (!overlay_) {
        overlay_ = std::make_unique<render::OverlayPass>(meshes_);
    }
    const std::vector<glm::mat4>& world = frame.world;
    const scene::CameraState& camera = frame.camera;
    const double timeSeconds = frame.timeSeconds;
    const auto index = static_cast<std::size_t>(selected_);
    const scene::Object& object = scene.objects[index];
    const glm::mat4 viewProjection = camera.projection * camera.view;
    overlay_->drawOutline(object.mesh, viewProjection, world[index], {1.0f, 0.55f, 0.1f});
    if (!showCurves_) {
        return;
    }
    // The path of the object or, for a part of a moving group (a comet's tail), its carrier's.
    std::size_t carrier = index;
    scene::Transform::BezierPlacement bezier = object.transform.bezier(timeSeconds);
    while (!bezier.path && scene.objects[carrier].parent >= 0) {
        carrier = static_cast<std::size_t>(scene.objects[carrier].parent);
        bezier = scene.objects[carrier].transform.bezier(timeSeconds);
    }
    if (!bezier.path) {
        return;
    }
    // The curve lives in the carrier's parent's space, behind the steps written before it.
    const int parentIndex = scene.objects[carrier].parent;
    const glm::mat4 parent =
        parentIndex >= 0 ? world[static_cast<std::size_t>(parentIndex)] : glm::mat4(1.0f);
    const glm::mat4 toWorld = parent * bezier.before;
    const auto place = [&toWorld](const glm::dvec3& p) {
        return glm::vec3(toWorld * glm::vec4(glm::vec3(p), 1.0f));
    };
    std::vector<glm::vec3> polygon, curve;
    for (const glm::dvec3& p : bezier.path->points()) {
        polygon.push_back(place(p));
    }
    const int samples = 32 * static_cast<int>(bezier.path->segmentCount());
    for (int i = 0; i <= samples; ++i) {
        curve.push_back(place(bezier.path->position(static_cast<double>(i) / samples)));
    }
    overlay_->drawPolyline(polygon, viewProjection, {0.4f, 0.7f, 1.0f});
    overlay_->drawPolyline(curve, viewProjection, {1.0f, 1.0f, 0.3f});
}

} // namespace shadelab::viewer
