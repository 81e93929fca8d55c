// SPDX-License-Identifier: MIT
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
    return evaluate(material, point, lights, ambientIntensity, nullptr);
}

glm::dvec3 evaluate(const Material& material, const SurfacePoint& point,
                    std::span<const LightSample> lights, const glm::dvec3& ambientIntensity,
                    ReflectOverride reflectOverride) {
    const ModelInfo& info = model(material.model);
    const ReflectFunction reflect = reflectOverride ? reflectOverride : info.reflect;
    if (!info.usesLights) {
        // An unlit colour is light the surface gives off: the emissive part (docs/lighting.md).
        return drawsTerm(point.term, Term::Emissive)
                   ? reflect(material, Frame{point.N, point.T, point.B, point.V, point.N})
                   : glm::dvec3(0.0);
    }
    glm::dvec3 color = drawsTerm(point.term, Term::Ambient)
                           ? info.ambient(material, ambientIntensity)
                           : glm::dvec3(0.0);
    for (const LightSample& light : lights) {
        const Frame frame{point.N, point.T, point.B, point.V, light.L, point.term};
        color += light.radiance * reflect(material, frame);
    }
    return color;
}

static double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

static double toneMapChannel(double x, ToneMap toneMap) {
    switch (toneMap) {
    case ToneMap::None:
        return x;
    case ToneMap::Reinhard:
        return x / (1.0 + x); // Reinhard et al. 2002, the simple global operator
    case ToneMap::Aces:
        // Narkowicz's 2015 fit of the ACES filmic curve; it maps 0 to 0 and saturates near 1.
        return (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    }
    return x;
}

glm::dvec3 exposeAndToneMap(const glm::dvec3& color, const DisplayTransform& transform) {
    const glm::dvec3 exposed = glm::max(color, 0.0) * std::exp2(transform.exposureEv);
    return {toneMapChannel(exposed.r, transform.toneMap),
            toneMapChannel(exposed.g, transform.toneMap),
            toneMapChannel(exposed.b, transform.toneMap)};
}

std::string_view toneMapName(ToneMap toneMap) {
    switch (toneMap) {
    case ToneMap::Reinhard:
        return "reinhard";
    case ToneMap::Aces:
        return "aces";
    case ToneMap::None:
        break;
    }
    return "none";
}

std::vector<std::string> toneMapNames() {
    std::vector<std::string> names;
    for (const ToneMap t : allToneMaps) {
        names.emplace_back(toneMapName(t));
    }
    return names;
}

std::optional<ToneMap> findToneMap(std::string_view name) {
    for (const ToneMap t : allToneMaps) {
        if (toneMapName(t) == name) {
            return t;
        }
    }
    return std::nullopt;
}

glm::dvec3 toDisplay(const glm::dvec3& color, bool srgb, const DisplayTransform& transform) {
    // Without a transform C stays exactly as it was, negative values included, so the clamp
    // below is LIGHTING.md's and every existing output is unchanged.
    const glm::dvec3 mapped =
        transform == DisplayTransform{} ? color : exposeAndToneMap(color, transform);
    glm::dvec3 c = glm::clamp(mapped, 0.0, 1.0);
    if (srgb) {
        c = {srgbEncode(c.r), srgbEncode(c.g), srgbEncode(c.b)};
    }
    return c;
}

} // namespace shadelab::lighting
