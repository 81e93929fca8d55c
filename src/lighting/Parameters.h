// SPDX-License-Identifier: MIT
#pragma once
// The one table of the material's parameters: a row per parameter, which everything that
// reads, writes, shows, edits or uploads a material iterates (the scene loader and writer, the
// figure options, the viewer's panel, `shadelab models`, the presets, the draw list's material
// key, and the std140 MaterialBlock of render/MaterialBlock.h). A new parameter is a field
// of Material, one row here and its use in a model's GLSL and C++ function
// (docs/architecture.md, "A new material parameter").
//
// Sections: the row · the table · reading and writing a value.

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include <glm/vec3.hpp>

#include "lighting/Material.h"

namespace shadelab::lighting {

// -- the row --------------------------------------------------------------------------------

enum class ParameterKind : std::uint8_t {
    Colour, // glm::vec3; a grey may be written as one number
    Scalar, // float
    Choice, // an enum, written by name; `choices` lists the names in the enum's order
};

inline constexpr double noUpperBound = std::numeric_limits<double>::infinity();

// The values a scene file or an option may give: from min (inclusive unless minExclusive) to
// max (inclusive; noUpperBound for none). A colour's bound holds for each channel.
struct ValidRange {
    double min = 0.0;
    bool minExclusive = false;
    double max = noUpperBound;

    bool contains(double value) const {
        return (minExclusive ? value > min : value >= min) && value <= max;
    }
    // "each >= 0", "> 0 and <= 1", "in [0, 1]": what an error message says is allowed.
    std::string describe(ParameterKind kind) const;
};

// What a slider offers, narrower than the valid range: where the picture changes.
struct SliderRange {
    float min = 0.0f;
    float max = 1.0f;
    bool logarithmic = false; // exponents (h, nu, nv) span orders of magnitude
};

// A choice row's field, read and written as the index of its name. Through functions because
// each choice is its own enum type (Distribution, AlphaMode), so one member pointer cannot.
struct ChoiceField {
    int (*get)(const Material&) = nullptr;
    void (*set)(Material&, int) = nullptr;
};

template <auto Field> constexpr ChoiceField choiceField() {
    return {[](const Material& m) { return static_cast<int>(m.*Field); },
            [](Material& m, int index) {
                using Enum = std::remove_reference_t<decltype(m.*Field)>;
                m.*Field = static_cast<Enum>(index);
            }};
}

struct Parameter {
    std::string_view key;   // the scene-file key, the option --key and the GLSL field
    std::string_view label; // the panel's and the page's label, e.g. "rd diffuse"
    std::string_view doc;   // one line for `shadelab models --parameters` and the page
    ParameterKind kind;
    ValidRange valid;
    SliderRange slider;
    // Exactly one member pointer is set, the one of `kind`.
    glm::vec3 Material::*colour = nullptr;
    float Material::*scalar = nullptr;
    ChoiceField choice = {};
    std::span<const std::string_view> choices = {};
};

// -- the table ------------------------------------------------------------------------------

// Every parameter, in the order the writer writes them and the MaterialBlock lays them out.
std::span<const Parameter> parameters();
const Parameter* findParameter(std::string_view key);
// The parameters that `model` reads, in the table's order.
bool modelReads(ModelId model, std::string_view key);
// A surface row (emission, normal strength, opacity, alpha mode and cutoff): read by every
// model and so listed by none. The panel and the page show these after the model's own.
bool isSurfaceParameter(const Parameter& p);

// -- reading and writing a value --------------------------------------------------------------

// A value of any kind as three floats: a colour as it is, a scalar in x, y and z, and a choice
// as the index of its name. What a generic loop (presets, options, sliders) moves around.
glm::vec3 valueOf(const Parameter& p, const Material& m);
void setValue(const Parameter& p, Material& m, const glm::vec3& value);
// The name of a choice's current value ("ggx"); empty for other kinds.
std::string_view choiceName(const Parameter& p, const Material& m);
// The index of `name` among the choices; empty when it is none of them.
std::optional<int> findChoice(const Parameter& p, std::string_view name);

} // namespace shadelab::lighting
