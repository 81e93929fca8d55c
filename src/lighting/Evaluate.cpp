#include "lighting/Evaluate.h"

#include <cmath>

#include <glm/common.hpp>

#include "lighting/Registry.h"

namespace shadelab::lighting {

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
