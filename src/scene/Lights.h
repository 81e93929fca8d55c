// SPDX-License-Identifier: MIT
#pragma once
// Point, directional and spot lights, the flashlight that the camera carries, and the set of
// them that programs observe.

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/Camera.h"
#include "scene/Observer.h"

namespace shadelab::scene {

// A flashlight is a spot light whose position and direction the camera gives (LightSet keeps
// them current by observing the camera; see carryFlashlights).
enum class LightType { Point, Directional, Spot, Flashlight };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f}; // point and spot lights, world space
    glm::vec3 direction{0.0f, -1.0f,
                        0.0f}; // directional: the way the light travels; spot: where it points
    glm::vec3 color{1.0f};     // Li, linear RGB
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // [kc, kl, kq]: att = 1 / (kc + kl d + kq d^2)
    float innerDegrees = 15.0f;              // spot: full intensity inside this half-angle
    float outerDegrees = 20.0f; // spot: no light outside it; inner == outer is a hard edge
    bool enabled = true;        // the viewer's L key turns a flashlight off
    // SCENE_FORMAT.md "Shadows": objects that cast shadows block this light (default off, so a
    // file without the key means what it meant before).
    bool castsShadows = false;
    // attachedTo: the index of the object that carries this point or spot light, -1 for none.
    // Its position and direction above are then the placed (world) ones, and these the
    // object-space ones they are placed from (placedOnObject).
    int attachedTo = -1;
    glm::vec3 localPosition{0.0f};
    glm::vec3 localDirection{0.0f, -1.0f, 0.0f};

    static Light point(const glm::vec3& position, const glm::vec3& color = glm::vec3(1.0f),
                       const glm::vec3& attenuation = {1.0f, 0.0f, 0.0f});
    static Light directional(const glm::vec3& direction, const glm::vec3& color = glm::vec3(1.0f));
    static Light spot(const glm::vec3& position, const glm::vec3& direction, float innerDegrees,
                      float outerDegrees, const glm::vec3& color = glm::vec3(1.0f),
                      const glm::vec3& attenuation = {1.0f, 0.0f, 0.0f});
    static Light flashlight(float innerDegrees = 10.0f, float outerDegrees = 14.0f,
                            const glm::vec3& color = glm::vec3(1.0f),
                            const glm::vec3& attenuation = {1.0f, 0.0f, 0.05f});

    bool isPositional() const { return type != LightType::Directional; }
    bool hasCone() const { return type == LightType::Spot || type == LightType::Flashlight; }
    bool operator==(const Light&) const = default;
};

// The shaders hold this many lights of any type; the scene loader rejects more.
inline constexpr std::size_t maxLights = 16;
// At most this many lights of a scene cast shadows (SCENE_FORMAT.md); a fifth is an error.
inline constexpr std::size_t maxShadowLights = 4;

// What observers of the lights receive: every light and the ambient intensity, by value.
struct LightsState {
    std::vector<Light> lights;
    glm::vec3 ambient{1.0f}; // Ia
};

class LightSet {
public:
    LightSet() = default;
    explicit LightSet(LightsState state) : state_(std::move(state)) {}
    // Moving keeps a camera subscription (carryFlashlights) pointed at the new address.
    LightSet(LightSet&& other) noexcept;
    LightSet& operator=(LightSet&& other) noexcept;
    LightSet(const LightSet&) = delete;
    LightSet& operator=(const LightSet&) = delete;
    ~LightSet() = default;

    const LightsState& state() const { return state_; }
    const std::vector<Light>& lights() const { return state_.lights; }
    const glm::vec3& ambient() const { return state_.ambient; }

    void set(std::size_t index, const Light& light);
    void add(const Light& light);
    void setAmbient(const glm::vec3& ambient);
    void setAll(LightsState state);

    // Observes `camera` so that every flashlight sits at the eye and points along the view,
    // after every camera move. Observers of the lights are notified only when a flashlight
    // actually moved. Calling it again moves the subscription to the new camera.
    void carryFlashlights(Camera& camera);

    // Places every light attached to an object from the objects' world matrices of this frame
    // (index i is object i's). Observers are notified only when a light actually moved, so a
    // frame in which nothing moved uploads nothing.
    void placeAttached(const std::vector<glm::mat4>& worldMatrices);

    // Observing does not change the lights, so a const set can be observed.
    [[nodiscard]] Subscription subscribe(Subject<LightsState>::Observer observer) const {
        return subject_.subscribe(std::move(observer), state_);
    }

private:
    void followCamera(const CameraState& camera);
    // A flashlight where the last camera notification put it; any other light as it is.
    Light placedAtCamera(const Light& light) const;

    LightsState state_;
    mutable Subject<LightsState> subject_; // its observers, not its state
    // Where this set lives now: the camera's observer reaches the set through it, so a moved
    // set (a Scene returned by value) is still the one that is updated.
    std::shared_ptr<LightSet*> self_ = std::make_shared<LightSet*>(this);
    Subscription cameraSubscription_;
    std::optional<CameraState> lastCamera_;
};

// Where a light attached to an object with world matrix M is: M · localPosition, and
// normalize(mat3(M) · localDirection).
Light placedOnObject(const Light& attached, const glm::mat4& world);

// Where a flashlight carried by a camera in this state is, and where it points.
Light placedFlashlight(const Light& flashlight, const glm::vec3& eye, const glm::vec3& forward);

} // namespace shadelab::scene
