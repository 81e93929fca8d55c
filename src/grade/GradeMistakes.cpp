// SPDX-License-Identifier: MIT
// The catalogue of mistakes (GradeMistakes.h). Each wrong c(L) is written here as a student
// writes it, from LIGHTING.md's formula with the one mistake in it; the engine's own mistakes
// (attenuation, renormalisation) are flags of the reference itself.

#include "grade/GradeMistakes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "lighting/Models.h"
#include "lighting/Registry.h"

namespace shadelab::grade {
namespace {

using glm::dvec3;
using lighting::Frame;
using lighting::Material;
using reference::ReferenceMistake;

double positive(double x) {
    return std::max(x, 0.0);
}
// As the models do (lighting/Models.cpp): no highlight where the cosine is 0, whatever h.
double cosinePower(double cosine, double h) {
    return cosine > 0.0 ? std::pow(std::min(cosine, 1.0), h) : 0.0;
}
dvec3 unitHalf(const Frame& f) {
    const dvec3 v = f.L + f.V;
    return glm::dot(v, v) > 1e-24 ? glm::normalize(v) : f.N;
}

// -- wrong c(L), each one model's -------------------------------------------------------------

dvec3 phongWithoutGuard(const Material& m, const Frame& f) {
    const double nl = glm::dot(f.N, f.L);
    const dvec3 r = 2.0 * nl * f.N - f.L;
    return dvec3(m.rd) * positive(nl) + dvec3(m.rs) * cosinePower(glm::dot(r, f.V), m.h);
}
dvec3 blinnWithoutGuard(const Material& m, const Frame& f) {
    return dvec3(m.rd) * positive(glm::dot(f.N, f.L)) +
           dvec3(m.rs) * cosinePower(glm::dot(f.N, unitHalf(f)), m.h);
}
// reflect(L, N) = L - 2 (N.L) N, the mirror of the wrong way round: -R.
dvec3 phongReflectOfL(const Material& m, const Frame& f) {
    const double nl = glm::dot(f.N, f.L);
    dvec3 c = dvec3(m.rd) * positive(nl);
    if (nl > 0.0) {
        c += dvec3(m.rs) * cosinePower(glm::dot(f.L - 2.0 * nl * f.N, f.V), m.h);
    }
    return c;
}
// H = L + V, its length up to 2 raising N.H above 1.
dvec3 blinnHalfNotNormalised(const Material& m, const Frame& f) {
    const double nl = glm::dot(f.N, f.L);
    dvec3 c = dvec3(m.rd) * positive(nl);
    if (nl > 0.0) {
        const double nh = glm::dot(f.N, f.L + f.V);
        c += dvec3(m.rs) * (nh > 0.0 ? std::pow(nh, static_cast<double>(m.h)) : 0.0);
    }
    return c;
}
// Cook-Torrance's F taken at N.V: its specular term times F(N.V) / F(V.H), per channel, so the
// rest of the term is the model's own (lighting/Models.cpp).
dvec3 cookTorranceFresnelOfNV(const Material& m, const Frame& f) {
    const dvec3 right = lighting::reflectCookTorrance(m, f);
    const dvec3 diffuse = dvec3(m.rd) * positive(glm::dot(f.N, f.L));
    const auto schlick = [&](double cosine) {
        const double x = 1.0 - std::clamp(cosine, 0.0, 1.0);
        return dvec3(m.f0) + (1.0 - dvec3(m.f0)) * (x * x * x * x * x);
    };
    const dvec3 atVH = schlick(std::max(glm::dot(f.V, unitHalf(f)), 1e-6));
    const dvec3 atNV = schlick(glm::dot(f.N, f.V));
    dvec3 c = diffuse;
    for (int k = 0; k < 3; ++k) {
        c[k] += atVH[k] > 1e-12 ? (right[k] - diffuse[k]) * atNV[k] / atVH[k] : 0.0;
    }
    return c;
}

// -- wrong c(L) for any model ---------------------------------------------------------------------

template <lighting::ReflectFunction F> dvec3 eyeToPoint(const Material& m, const Frame& f) {
    Frame g = f;
    g.V = -f.V;
    return F(m, g);
}
// (N.L) where (N.L)+ is written: the diffuse term goes negative on the dark side.
template <lighting::ReflectFunction F> dvec3 unclamped(const Material& m, const Frame& f) {
    return F(m, f) + dvec3(m.rd) * std::min(glm::dot(f.N, f.L), 0.0);
}

struct PerModel {
    std::string_view model;
    lighting::ReflectFunction eyeToPoint, unclamped;
};
constexpr PerModel perModel[] = {
    {"lambert", nullptr, unclamped<lighting::reflectLambert>},
    {"phong", eyeToPoint<lighting::reflectPhong>, unclamped<lighting::reflectPhong>},
    {"blinn", eyeToPoint<lighting::reflectBlinn>, unclamped<lighting::reflectBlinn>},
    {"cook-torrance", eyeToPoint<lighting::reflectCookTorrance>,
     unclamped<lighting::reflectCookTorrance>},
    {"strauss", eyeToPoint<lighting::reflectStrauss>, nullptr},
    {"ward", eyeToPoint<lighting::reflectWard>, nullptr},
    {"ashikhmin-shirley", eyeToPoint<lighting::reflectAshikhminShirley>, nullptr},
};
const PerModel* perModelOf(lighting::ModelId id) {
    const std::string_view name = lighting::model(id).name;
    for (const PerModel& p : perModel) {
        if (p.model == name) {
            return &p;
        }
    }
    return nullptr;
}

// lighting() that returns vec3(0.0): the untouched starter of `shadelab exercise`.
dvec3 noLight(const Material&, const Frame&) {
    return dvec3(0.0);
}

template <lighting::ReflectFunction F> ReferenceMistake reflecting(lighting::ModelId) {
    return {.reflect = F};
}

const Mistake catalogue[] = {
    {"no light at all: lighting() returns vec3(0.0), as the untouched starter does",
     "lambert phong blinn cook-torrance strauss ward ashikhmin-shirley",
     "return vec3(0.0); the TODO of `shadelab exercise` still there", reflecting<noLight>},
    {"the highlight missing: the diffuse term alone", "phong blinn cook-torrance",
     "rd * max(dot(N, L), 0.0) and nothing else", reflecting<lighting::reflectLambert>},
    {"specular without the facing guard", "phong blinn",
     "the highlight added where N.L <= 0 too: no `if (dot(N, L) > 0.0)` around it",
     [](lighting::ModelId id) {
         return ReferenceMistake{.reflect = lighting::model(id).name == "blinn"
                                                ? blinnWithoutGuard
                                                : phongWithoutGuard};
     }},
    {"R = reflect(L, N) instead of reflect(-L, N) (or V from the eye to the point: the same "
     "picture in Phong)",
     "phong", "vec3 R = reflect(L, N); GLSL's reflect wants the incident vector, -L",
     reflecting<phongReflectOfL>},
    {"H not normalised", "blinn", "vec3 H = L + V; without normalize()",
     reflecting<blinnHalfNotNormalised>},
    {"Blinn's N.H with Phong's exponent (the half vector where R.V is asked)", "phong",
     "pow(max(dot(N, H), 0.0), h) where pow(max(dot(R, V), 0.0), h) is asked",
     reflecting<lighting::reflectBlinn>},
    {"Phong's R.V where Blinn's N.H is asked", "blinn",
     "pow(max(dot(R, V), 0.0), h) where pow(max(dot(N, H), 0.0), h) is asked",
     reflecting<lighting::reflectPhong>},
    {"Fresnel of N.V instead of V.H", "cook-torrance",
     "F = f0 + (1 - f0) * pow(1 - dot(N, V), 5) where dot(V, H) is right",
     reflecting<cookTorranceFresnelOfNV>},
    {"the clamp x+ missing", "lambert phong blinn cook-torrance",
     "rd * dot(N, L) where rd * max(dot(N, L), 0.0) is right: the dark side goes negative",
     [](lighting::ModelId id) {
         const PerModel* p = perModelOf(id);
         return ReferenceMistake{.reflect = p ? p->unclamped : nullptr};
     }},
    {"V pointing from the eye to the point", "blinn cook-torrance strauss ward ashikhmin-shirley",
     "V = normalize(P - eye), or -V used, where V points from the point to the eye",
     [](lighting::ModelId id) {
         const PerModel* p = perModelOf(id);
         return ReferenceMistake{.reflect = p ? p->eyeToPoint : nullptr};
     }},
    {"attenuation missing", "lambert phong blinn cook-torrance strauss ward ashikhmin-shirley",
     "the engine's: a point light's 1 / (kc + kl d + kq d^2) left out (not a model file's)",
     [](lighting::ModelId) { return ReferenceMistake{.noAttenuation = true}; }},
    {"vectors not renormalised after interpolation",
     "lambert phong blinn cook-torrance strauss ward ashikhmin-shirley",
     "the engine's: the interpolated normal used without normalize() (not a model file's)",
     [](lighting::ModelId) { return ReferenceMistake{.unnormalisedNormal = true}; }},
};

} // namespace

std::span<const Mistake> mistakeCatalogue() {
    return catalogue;
}

bool inCatalogueOf(const Mistake& mistake, std::string_view model) {
    std::string_view rest = mistake.models;
    while (!rest.empty()) {
        const std::size_t space = rest.find(' ');
        if (rest.substr(0, space) == model) {
            return true;
        }
        rest = space == std::string_view::npos ? std::string_view{} : rest.substr(space + 1);
    }
    return false;
}

} // namespace shadelab::grade
