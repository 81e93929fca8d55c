#include "lighting/Evaluate.h"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "lighting/Registry.h"

namespace shadelab::lighting {

SurfacePoint makeSurfacePoint(const glm::dvec3& N, const glm::dvec3& tangent, const glm::dvec3& V) {
    glm::dvec3 T = tangent - N * glm::dot(N, tangent);
    const double length2 = glm::dot(T, T);
    if (length2 < 1e-12) {
        const glm::dvec3 c = glm::cross(glm::dvec3(0.0, 1.0, 0.0), N);
        T = glm::dot(c, c) < 1e-12 ? glm::dvec3(1.0, 0.0, 0.0) : c;
        T = glm::normalize(T - N * glm::dot(N, T));
    } else {
        T /= std::sqrt(length2);
    }
    return {N, T, glm::cross(N, T), V};
}

glm::dvec3 evaluate(const Material& material, const SurfacePoint& point,
                    std::span<const LightSample> lights, const glm::dvec3& ambientIntensity) {
    const ModelInfo& info = model(material.model);
    glm::dvec3 color = info.ambient(material, ambientIntensity);
    if (!info.usesLights) {
        return info.reflect(material, Frame{point.N, point.T, point.B, point.V, point.N});
    }
    for (const LightSample& light : lights) {
        const Frame frame{point.N, point.T, point.B, point.V, light.L};
        color += light.radiance * info.reflect(material, frame);
    }
    return color;
}

static double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

glm::dvec3 toDisplay(const glm::dvec3& color, bool srgb) {
    glm::dvec3 c = glm::clamp(color, 0.0, 1.0);
    if (srgb) {
        c = {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)};
    }
    return c;
}

} // namespace shadelab::lighting
