#pragma once
// Point and directional lights, and the set of them that programs observe.

#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/Observer.h"

namespace shadelab::scene {

enum class LightType { Point, Directional };

struct Light {
    LightType type = LightType::Point;
    glm::vec3 position{0.0f};                // point lights, world space
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // directional lights: the way the light travels
    glm::vec3 color{1.0f};                   // Li, linear RGB
    glm::vec3 attenuation{1.0f, 0.0f, 0.0f}; // [kc, kl, kq]: att = 1 / (kc + kl d + kq d^2)

    static Light point(const glm::vec3& position, const glm::vec3& color = glm::vec3(1.0f),
                       const glm::vec3& attenuation = {1.0f, 0.0f, 0.0f});
    static Light directional(const glm::vec3& direction, const glm::vec3& color = glm::vec3(1.0f));
};

// The shaders hold this many lights; the scene loader rejects more.
inline constexpr std::size_t maxLights = 16;

// What observers of the lights receive: every light and the ambient intensity, by value.
struct LightsState {
    std::vector<Light> lights;
    glm::vec3 ambient{1.0f}; // Ia
};

class LightSet {
public:
    LightSet() = default;
    explicit LightSet(LightsState state) : state_(std::move(state)) {}

    const LightsState& state() const { return state_; }
    const std::vector<Light>& lights() const { return state_.lights; }
    const glm::vec3& ambient() const { return state_.ambient; }

    void set(std::size_t index, const Light& light);
    void add(const Light& light);
    void setAmbient(const glm::vec3& ambient);
    void setAll(LightsState state);

    [[nodiscard]] Subscription subscribe(Subject<LightsState>::Observer observer) {
        return subject_.subscribe(std::move(observer), state_);
    }

private:
    LightsState state_;
    Subject<LightsState> subject_;
};

} // namespace shadelab::scene
