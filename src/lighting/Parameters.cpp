// SPDX-License-Identifier: MIT
#include "lighting/Parameters.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "lighting/Registry.h"

namespace shadelab::lighting {
namespace {

using namespace std::string_view_literals;
using K = ParameterKind;
using M = Material;

constexpr std::array distributionNames{"beckmann"sv, "ggx"sv};        // Distribution's order
constexpr std::array alphaModeNames{"opaque"sv, "blend"sv, "mask"sv}; // AlphaMode's order

// The ranges are LIGHTING.md's: what the formulas are defined for. The sliders cover where the
// picture changes; a scene file may go past them within the valid range.
const Parameter table[] = {
    {.key = "ra",
     .label = "ra ambient",
     .doc = "ambient reflectance: the share of the scene's ambient light Ia reflected",
     .kind = K::Colour,
     .valid = {},
     .slider = {},
     .colour = &M::ra},
    {.key = "rd",
     .label = "rd diffuse",
     .doc = "diffuse reflectance: the object's colour",
     .kind = K::Colour,
     .valid = {},
     .slider = {},
     .colour = &M::rd},
    {.key = "rs",
     .label = "rs specular",
     .doc = "specular reflectance: the highlight's colour",
     .kind = K::Colour,
     .valid = {},
     .slider = {},
     .colour = &M::rs},
    {.key = "h",
     .label = "h shininess",
     .doc = "Phong and Blinn exponent: larger is a smaller, sharper highlight",
     .kind = K::Scalar,
     .valid = {},
     .slider = {.min = 0.0f, .max = 512.0f, .logarithmic = true},
     .scalar = &M::h},
    {.key = "roughness",
     .label = "roughness m",
     .doc = "Cook-Torrance microfacet roughness: the spread of the facets' slopes",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .minExclusive = true, .max = 1.0},
     .slider = {.min = 0.01f, .max = 1.0f},
     .scalar = &M::roughness},
    {.key = "f0",
     .label = "f0 Fresnel",
     .doc = "Cook-Torrance Fresnel reflectance at normal incidence (0.04 for plastics)",
     .kind = K::Colour,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .colour = &M::f0},
    {.key = "distribution",
     .label = "distribution",
     .doc = "Cook-Torrance facet distribution D: beckmann or ggx",
     .kind = K::Choice,
     .valid = {},
     .slider = {},
     .choice = choiceField<&M::distribution>(),
     .choices = distributionNames},
    {.key = "smoothness",
     .label = "smoothness",
     .doc = "Strauss s: 0 is chalk, 1 a mirror-like highlight",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::smoothness},
    {.key = "metalness",
     .label = "metalness",
     .doc = "Strauss m: 1 tints the highlight with rd, as metals do",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::metalness},
    {.key = "transparency",
     .label = "transparency",
     .doc = "Strauss t: the share of light the surface lets through",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::transparency},
    {.key = "alphaX",
     .label = "alphaX",
     .doc = "Ward roughness along the tangent",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .minExclusive = true},
     .slider = {.min = 0.01f, .max = 1.0f},
     .scalar = &M::alphaX},
    {.key = "alphaY",
     .label = "alphaY",
     .doc = "Ward roughness along the bitangent",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .minExclusive = true},
     .slider = {.min = 0.01f, .max = 1.0f},
     .scalar = &M::alphaY},
    {.key = "nu",
     .label = "nu",
     .doc = "Ashikhmin-Shirley exponent along the tangent",
     .kind = K::Scalar,
     .valid = {},
     .slider = {.min = 0.0f, .max = 1000.0f, .logarithmic = true},
     .scalar = &M::nu},
    {.key = "nv",
     .label = "nv",
     .doc = "Ashikhmin-Shirley exponent along the bitangent",
     .kind = K::Scalar,
     .valid = {},
     .slider = {.min = 0.0f, .max = 1000.0f, .logarithmic = true},
     .scalar = &M::nv},
    // Surface rows, read by every model and listed by none (docs/lighting.md, "Maps").
    {.key = "emissive",
     .label = "emissive",
     .doc = "light the surface gives off, added unlit to its colour (times an emissiveMap)",
     .kind = K::Colour,
     .valid = {},
     .slider = {},
     .colour = &M::emissive},
    {.key = "normalStrength",
     .label = "normal strength",
     .doc = "how far a normalMap tilts the normal: 0 flat, 1 as the map is",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 8.0},
     .slider = {.min = 0.0f, .max = 2.0f},
     .scalar = &M::normalStrength},
    // Transparency rows, read by every model (docs/lighting.md, "Transparency").
    {.key = "opacity",
     .label = "opacity",
     .doc = "alpha of the surface, times the colour texture's alpha: 0 clear, 1 solid",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::opacity},
    {.key = "alphaMode",
     .label = "alpha mode",
     .doc = "what alpha does: opaque (ignored), blend (over what is behind) or mask (cut-out)",
     .kind = K::Choice,
     .valid = {},
     .slider = {},
     .choice = choiceField<&M::alphaMode>(),
     .choices = alphaModeNames},
    {.key = "alphaCutoff",
     .label = "alpha cutoff",
     .doc = "mask: the alpha below which the surface is cut out",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::alphaCutoff},
#ifdef SHADELAB_TEST_PARAMETER
    // Only in the build of tests/parameter-row: proves that a row is all a parameter needs.
    {.key = "testGloss",
     .label = "testGloss",
     .doc = "a parameter that exists only to test the table",
     .kind = K::Scalar,
     .valid = {.min = 0.0, .max = 1.0},
     .slider = {},
     .scalar = &M::testGloss},
#endif
};

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

} // namespace

std::string ValidRange::describe(ParameterKind kind) const {
    const std::string each = kind == ParameterKind::Colour ? "each " : "";
    if (max == noUpperBound) {
        return each + (minExclusive ? "> " : ">= ") + number(min);
    }
    if (minExclusive) {
        return each + "> " + number(min) + " and <= " + number(max);
    }
    return each + "in [" + number(min) + ", " + number(max) + "]";
}

std::span<const Parameter> parameters() {
    return table;
}

const Parameter* findParameter(std::string_view key) {
    const auto found = std::find_if(std::begin(table), std::end(table),
                                    [key](const Parameter& p) { return p.key == key; });
    return found == std::end(table) ? nullptr : &*found;
}

bool modelReads(ModelId id, std::string_view key) {
    const auto keys = model(id).parameters;
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool isSurfaceParameter(const Parameter& p) {
    for (std::size_t k = 0; k < models().size(); ++k) {
        if (modelReads(static_cast<ModelId>(k), p.key)) {
            return false;
        }
    }
    return true;
}

glm::vec3 valueOf(const Parameter& p, const Material& m) {
    switch (p.kind) {
    case ParameterKind::Colour:
        return m.*p.colour;
    case ParameterKind::Scalar:
        return glm::vec3(m.*p.scalar);
    case ParameterKind::Choice:
        return glm::vec3(static_cast<float>(p.choice.get(m)));
    }
    return {};
}

void setValue(const Parameter& p, Material& m, const glm::vec3& value) {
    switch (p.kind) {
    case ParameterKind::Colour:
        m.*p.colour = value;
        break;
    case ParameterKind::Scalar:
        m.*p.scalar = value.x;
        break;
    case ParameterKind::Choice:
        p.choice.set(m, static_cast<int>(value.x));
        break;
    }
}

std::string_view choiceName(const Parameter& p, const Material& m) {
    if (p.kind != ParameterKind::Choice) {
        return {};
    }
    const auto index = static_cast<std::size_t>(p.choice.get(m));
    return index < p.choices.size() ? p.choices[index] : std::string_view{};
}

std::optional<int> findChoice(const Parameter& p, std::string_view name) {
    for (std::size_t i = 0; i < p.choices.size(); ++i) {
        if (p.choices[i] == name) {
            return static_cast<int>(i);
        }
    }
    return std::nullopt;
}

} // namespace shadelab::lighting
