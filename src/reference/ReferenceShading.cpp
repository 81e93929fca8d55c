// SPDX-License-Identifier: MIT
// Shading one pixel of the reference (see ReferenceShading.h).

#include "reference/ReferenceShading.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "lighting/Attenuation.h"
#include "lighting/Evaluate.h"
#include "lighting/Registry.h"
#include "lighting/Spot.h"
#include "reference/EnvironmentIntegrals.h"
#include "reference/MapShading.h"
#include "reference/ShadowRays.h"
#include "reference/TextureSampling.h"

namespace shadelab::reference {
namespace {

using glm::dvec3;

// Which lights a sum takes. `part` -1: every light, less the shadow-casting ones set in
// `blocked` (Phong, per pixel). With shadows, Gouraud and flat carry the sum in parts
// (LIGHTING.md, "With shadows"): part 0 is the ambient and the lights that cast no shadow,
// part k >= 1 the term of shadow-casting light k - 1 alone.
struct Selection {
    int part = -1;
    std::uint8_t blocked = 0;
    double occlusion = 1.0; // an occlusion map's value: it multiplies the ambient light
    bool takes(const PlacedLight& light) const {
        if (part < 0) {
            return light.shadowSlot < 0 || (blocked & (1u << light.shadowSlot)) == 0;
        }
        return part == 0 ? light.shadowSlot < 0 : light.shadowSlot == part - 1;
    }
};

// LIGHTING.md's C at world point P, unclamped, over the selected lights.
dvec3 shadeAt(const LightingContext& ctx, const lighting::Material& material, const dvec3& P,
              const dvec3& N, const dvec3& tangent, Selection selection = {}) {
    if (selection.part > 0 && !lighting::model(material.model).usesLights) {
        return dvec3(0.0); // `constant` is all in part 0
    }
    lighting::SurfacePoint point =
        lighting::makeSurfacePoint(N, tangent, glm::normalize(ctx.eye - P));
    point.term = ctx.term;
    std::vector<lighting::LightSample> samples;
    samples.reserve(ctx.lights.size());
    for (const PlacedLight& light : ctx.lights) {
        if (!selection.takes(light)) {
            continue;
        }
        if (light.type == scene::LightType::Directional) {
            samples.push_back({-glm::normalize(light.direction), light.color});
            continue;
        }
        const dvec3 toLight = light.position - P;
        const double d = glm::length(toLight);
        const dvec3 L = toLight / d;
        double factor =
            ctx.mistake.noAttenuation ? 1.0 : lighting::attenuation(light.attenuation, d);
        if (light.type == scene::LightType::Spot || light.type == scene::LightType::Flashlight) {
            const double cosTheta = glm::dot(-L, glm::normalize(light.direction));
            factor *= lighting::spotFactor(cosTheta, light.cosInner, light.cosOuter);
        }
        samples.push_back({L, light.color * factor});
    }
    const dvec3 color = lighting::evaluate(
        material, point, samples,
        selection.part <= 0 ? ctx.ambient * selection.occlusion : dvec3(0.0), ctx.mistake.reflect);
    if (ctx.environment && selection.part <= 0 && lighting::model(material.model).usesLights) {
        // With the ambient term: unshadowed, and scaled by an occlusion map.
        return color + ctx.environment->term(material, point) * selection.occlusion;
    }
    return color;
}

// LIGHTING.md, "With a texture": C = t (.) K + S, with S the colour at rd = ra = 0 and K
// what rd and ra add. Every mode evaluates K and S where it evaluates C and combines them with
// the texel per pixel; Phong shading too, here, which the GPU computes as C(rd t, ra t)
// instead, so the affine form itself is under test.
struct AffineColor {
    dvec3 K{0.0}, S{0.0};
};

AffineColor shadeAffine(const LightingContext& ctx, const lighting::Material& material,
                        const dvec3& P, const dvec3& N, const dvec3& tangent,
                        Selection selection = {}) {
    lighting::Material untextured = material;
    untextured.rd = glm::vec3(0.0f);
    untextured.ra = glm::vec3(0.0f);
    const dvec3 S = shadeAt(ctx, untextured, P, N, tangent, selection);
    return {shadeAt(ctx, material, P, N, tangent, selection) - S, S};
}

int shadowLightCount(const LightingContext& ctx) {
    int count = 0;
    for (const PlacedLight& light : ctx.lights) {
        count += light.shadowSlot >= 0 ? 1 : 0;
    }
    return count;
}

std::uint8_t blockedAt(const LightingContext& ctx, const dvec3& P) {
    std::uint8_t blocked = 0;
    for (const PlacedLight& light : ctx.lights) {
        if (light.shadowSlot < 0) {
            continue;
        }
        const bool hit = light.type == scene::LightType::Directional
                             ? ctx.shadows->blockedAlong(P, -light.direction)
                             : ctx.shadows->blockedTowards(P, light.position);
        blocked |= static_cast<std::uint8_t>(hit ? 1u << light.shadowSlot : 0u);
    }
    return blocked;
}

// Where a mode evaluates lighting once for the whole pixel: the weights of the vertices it
// interpolates (Gouraud), or one point (flat's centroid, weight 1).
struct Evaluation {
    const dvec3* P[3];
    const dvec3* N[3];
    const dvec3* T[3];
    double weight[3];
    int count;
};

// The parts of LIGHTING.md's shadow rule, each interpolated, then weighted by visibility at
// the pixel: C = t (.) (K0 + sum v_l K_l) + S0 + sum v_l S_l, with t = 1 untextured.
AffineColor shadowedParts(const LightingContext& ctx, const lighting::Material& material,
                          const Evaluation& at, std::uint8_t blocked, bool textured) {
    AffineColor sum;
    for (int part = 0; part <= shadowLightCount(ctx); ++part) {
        if (part > 0 && (blocked & (1u << (part - 1))) != 0) {
            continue;
        }
        for (int k = 0; k < at.count; ++k) {
            const Selection selection{part, 0};
            if (textured) {
                const AffineColor c =
                    shadeAffine(ctx, material, *at.P[k], *at.N[k], *at.T[k], selection);
                sum.K += at.weight[k] * c.K;
                sum.S += at.weight[k] * c.S;
            } else {
                sum.S +=
                    at.weight[k] * shadeAt(ctx, material, *at.P[k], *at.N[k], *at.T[k], selection);
            }
        }
    }
    return sum;
}

} // namespace

std::vector<PlacedLight> placeLights(const scene::Scene& scene,
                                     const std::vector<glm::mat4>& models) {
    const scene::CameraDesc& camera = scene.camera.desc();
    std::vector<PlacedLight> placed;
    int slot = 0;
    for (const scene::Light& light : scene.lights.lights()) {
        if (!light.enabled) {
            continue;
        }
        PlacedLight p{light.type,
                      dvec3(light.position),
                      dvec3(light.direction),
                      dvec3(light.color),
                      dvec3(light.attenuation),
                      std::cos(glm::radians(static_cast<double>(light.innerDegrees))),
                      std::cos(glm::radians(static_cast<double>(light.outerDegrees))),
                      light.castsShadows ? slot++ : -1};
        if (light.type == scene::LightType::Flashlight) {
            p.position = dvec3(camera.eye);
            p.direction = dvec3(camera.target) - dvec3(camera.eye);
        }
        if (light.attachedTo >= 0) {
            const glm::dmat4 model(models[static_cast<std::size_t>(light.attachedTo)]);
            p.position = dvec3(model * glm::dvec4(dvec3(light.localPosition), 1.0));
            p.direction = glm::normalize(glm::dmat3(model) * dvec3(light.localDirection));
        }
        placed.push_back(p);
    }
    return placed;
}

ShadedPixel shadePixel(const LightingContext& ctx, const scene::SurfaceMaterial& surface,
                       const WorldVertex* const v[3], const dvec3& b) {
    const lighting::Material& material = surface.params;
    const bool textured = static_cast<bool>(surface.texture);
    const dvec3 P = b[0] * v[0]->position + b[1] * v[1]->position + b[2] * v[2]->position;
    ShadedPixel out;
    if (ctx.shadows) {
        out.blocked = blockedAt(ctx, P);
    }
    Selection lit{-1, out.blocked};
    const glm::dvec2 uv = b[0] * v[0]->uv + b[1] * v[1]->uv + b[2] * v[2]->uv;
    // Every mode: unlit, after the display transform; the emissive part of a term view.
    if (lighting::drawsTerm(ctx.term, lighting::Term::Emissive)) {
        out.emitted = emittedAt(surface, uv);
    }
    // docs/lighting.md, "Back faces": where the interpolated normal points away from the eye's
    // side of the triangle's plane, the back is seen, and every normal used is flipped (the
    // fragment stage asks the same of the derivatives of P; flat.geom of the face, below).
    const dvec3 plane =
        glm::cross(v[1]->position - v[0]->position, v[2]->position - v[0]->position);
    const dvec3 interpolated = b[0] * v[0]->normal + b[1] * v[1]->normal + b[2] * v[2]->normal;
    const double side =
        glm::dot(interpolated, plane) * glm::dot(ctx.eye - P, plane) < 0.0 ? -1.0 : 1.0;
    const dvec3 normals[3] = {side * v[0]->normal, side * v[1]->normal, side * v[2]->normal};
    AffineColor affine;
    switch (material.shading) {
    case lighting::Shading::Phong: {
        dvec3 N =
            side * (ctx.mistake.unnormalisedNormal ? interpolated : glm::normalize(interpolated));
        const dvec3 T = b[0] * v[0]->tangent + b[1] * v[1]->tangent + b[2] * v[2]->tangent;
        lighting::Material mapped = material;
        if (hasLightingMaps(surface)) {
            // The maps act per pixel in Phong shading only (docs/lighting.md, "Maps").
            const MappedPoint point = applyLightingMaps(surface, v, uv, N, T);
            mapped = point.material;
            N = point.N;
            lit.occlusion = point.occlusion;
        }
        if (!textured) {
            out.color = shadeAt(ctx, mapped, P, N, T, lit);
            return out;
        }
        affine = shadeAffine(ctx, mapped, P, N, T, lit);
        break;
    }
    case lighting::Shading::Gouraud: {
        if (ctx.shadows) {
            const Evaluation at{{&v[0]->position, &v[1]->position, &v[2]->position},
                                {&normals[0], &normals[1], &normals[2]},
                                {&v[0]->tangent, &v[1]->tangent, &v[2]->tangent},
                                {b[0], b[1], b[2]},
                                3};
            affine = shadowedParts(ctx, material, at, out.blocked, textured);
            break;
        }
        // Untextured, the vertex stage clamps its colour before interpolation; textured, it
        // passes K and S on unclamped, and the fragment clamps t K + S.
        for (int k = 0; k < 3; ++k) {
            if (textured) {
                const AffineColor at =
                    shadeAffine(ctx, material, v[k]->position, normals[k], v[k]->tangent);
                affine.K += b[k] * at.K;
                affine.S += b[k] * at.S;
            } else {
                out.color += b[k] * glm::clamp(shadeAt(ctx, material, v[k]->position, normals[k],
                                                       v[k]->tangent),
                                               0.0, 1.0);
            }
        }
        if (!textured) {
            return out;
        }
        break;
    }
    case lighting::Shading::Flat: {
        dvec3 face = glm::normalize(plane);
        if (glm::dot(face, v[0]->normal + v[1]->normal + v[2]->normal) < 0.0) {
            face = -face;
        }
        const dvec3 centroid = (v[0]->position + v[1]->position + v[2]->position) / 3.0;
        if (glm::dot(face, ctx.eye - centroid) < 0.0) {
            face = -face; // the back of the face is seen
        }
        const dvec3 tangent = (v[0]->tangent + v[1]->tangent + v[2]->tangent) / 3.0;
        if (ctx.shadows) {
            const Evaluation at{{&centroid}, {&face}, {&tangent}, {1.0}, 1};
            affine = shadowedParts(ctx, material, at, out.blocked, textured);
            break;
        }
        if (!textured) {
            out.color = glm::clamp(shadeAt(ctx, material, centroid, face, tangent), 0.0, 1.0);
            return out;
        }
        affine = shadeAffine(ctx, material, centroid, face, tangent);
        break;
    }
    }
    if (!textured) {
        out.color = affine.S; // with shadows, the untextured parts sum in S
        return out;
    }
    const dvec3 texel = sampleSurface(surface.texture.texture->image, uv, surface.texture.sampling);
    out.color = texel * affine.K + affine.S;
    return out;
}

} // namespace shadelab::reference
