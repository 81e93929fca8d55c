// SPDX-License-Identifier: MIT
// The starter files of `shadelab exercise` (ExerciseText.h).

#include "grade/ExerciseText.h"

#include <cmath>
#include <cstdio>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::grade {
namespace {

struct Sheet {
    std::string_view model;
    std::string_view formula; // docs/lighting.md's words, one comment line each
    std::string_view ambient; // the body of ambient(), given: the exercise is c(L)
};

// The ambient term is given, as the frame is: the exercise is each model's c(L). `constant`
// has no lights, so its one line to write is A = rd, with the scene's Ia = 1.
constexpr Sheet sheets[] = {
    {"constant",
     "C = rd. No lights, no ambient, no normals.\n"
     "Here: lighting() stays vec3(0.0); ambient() returns rd, as the scene's Ia = 1 multiplies it.",
     "    // TODO: C = rd\n    return vec3(0.0);"},
    {"lambert",
     "c = rd · (N·L)⁺. Brightest where the surface faces the light, black at the terminator,\n"
     "and the same from every viewpoint.",
     "    return ra;"},
    {"phong",
     "c = rd · (N·L)⁺ + [lit] · rs · ((R·V)⁺)^h, with R = 2(N·L)N − L, L mirrored about N.\n"
     "The [lit] factor (N·L > 0) keeps light behind the surface from leaking a highlight onto it.",
     "    return ra;"},
    {"blinn",
     "c = rd · (N·L)⁺ + [lit] · rs · ((N·H)⁺)^h, with H = normalize(L + V), the half vector.",
     "    return ra;"},
    {"cook-torrance",
     "c = rd · (N·L)⁺ + [lit ∧ seen] · rs ⊙ π · F · D · G / (4 · (N·V)).\n"
     "D: Beckmann exp(−tan²θh / m²) / (π · m² · cos⁴θh) with cos θh = N·H (distribution 0), or\n"
     "   GGX m² / (π · ((N·H)²(m² − 1) + 1)²) (distribution 1); m = roughness, not squared.\n"
     "G = min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).\n"
     "F = f0 + (1 − f0)(1 − V·H)⁵, Schlick's Fresnel term.",
     "    return ra;"},
    {"strauss",
     "rd_s = (1 − s³)(1 − t), d = 1 − m·s, hs = 3 / (1 − s) with s capped at 0.999,\n"
     "rn = (1 − t) − rd_s, rj = min(1, rn + (rn + 0.1) · j), j = F(α) · G(α) · G(γ) of the\n"
     "normalised angles α = acos(N·L)/(π/2) and γ = acos(N·V)/(π/2) (not of the cosines);\n"
     "F(x) = (1/(x − 1.12)² − 1/1.12²) / (1/(1 − 1.12)² − 1/1.12²),\n"
     "G(x) = (1/(1 − 1.01)² − 1/(x − 1.01)²) / (1/(1 − 1.01)² − 1/1.01²);\n"
     "Cs = 1 + m · (1 − F(α)) · (C − 1), the highlight's colour, C = rd.\n"
     "c = (N·L)⁺ · d · rd_s · C + [lit] · ((R·V)⁺)^hs · rj · Cs.",
     "    float s = min(smoothness, 0.999);\n"
     "    return rd * (1.0 - s * s * s) * (1.0 - transparency);"},
    {"ward",
     "c = (N·L)⁺ · (rd + [lit ∧ seen] · rs · exp(−((H·T/αx)² + (H·B/αy)²) / (N·H)²) /\n"
     "(4 · αx · αy · √((N·L)(N·V)))), with T = X and B = Y, Ward's original form.",
     "    return ra;"},
    {"ashikhmin-shirley",
     "c = [lit ∧ seen] · π · (N·L) · (ρd + ρs), with\n"
     "ρs = √((nu + 1)(nv + 1)) / (8π) · (N·H)^((nu (H·T)² + nv (H·B)²) / (1 − (N·H)²)) /\n"
     "     ((H·V) · max(N·L, N·V)) · F, and F = Rs + (1 − Rs)(1 − H·V)⁵;\n"
     "ρd = 28 · Rd / (23π) · (1 − Rs) · (1 − (1 − (N·L)/2)⁵) · (1 − (1 − (N·V)/2)⁵);\n"
     "Rd = rd, Rs = rs, T = X, B = Y.",
     "    return ra;"},
};

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

// A declaration in the file's format, with the built-in's name, range and default.
std::string declaration(const lighting::Parameter& p, const lighting::Material& defaults) {
    const glm::vec3 value = lighting::valueOf(p, defaults);
    if (p.kind == lighting::ParameterKind::Colour) {
        return "color " + std::string(p.key) + " " + number(value.x) + " " + number(value.y) + " " +
               number(value.z) + "  # " + std::string(p.doc);
    }
    double min = p.valid.min, max = p.valid.max;
    if (p.valid.minExclusive) {
        min = p.slider.min; // the file's range is closed: the slider's start is inside
    }
    if (std::isinf(max)) {
        max = p.slider.max;
    }
    std::string doc(p.doc);
    if (p.kind == lighting::ParameterKind::Choice) {
        min = 0.0;
        max = static_cast<double>(p.choices.size() - 1);
        doc += " (";
        for (std::size_t i = 0; i < p.choices.size(); ++i) {
            doc += (i ? ", " : "") + std::to_string(i) + " " + std::string(p.choices[i]);
        }
        doc += ")";
    }
    return "float " + std::string(p.key) + " " + number(min) + " " + number(max) + " " +
           number(value.x) + "  # " + doc;
}

std::string commented(std::string_view text) {
    std::string out = "# ";
    for (const char c : text) {
        out += c;
        if (c == '\n') {
            out += "#   ";
        }
    }
    return out + "\n";
}

} // namespace

std::string exerciseStarter(lighting::ModelId model) {
    const lighting::ModelInfo& info = lighting::model(model);
    const Sheet* sheet = &sheets[0];
    for (const Sheet& s : sheets) {
        if (s.model == info.name) {
            sheet = &s;
        }
    }
    const lighting::Material defaults;
    std::string text = "analytic\n";
    text += "# shadelab exercise: the " + std::string(info.name) +
            " model (shadelab exercise, docs/exercises.md)\n#\n";
    text += commented(sheet->formula);
    text += "#\n# L points to the light, V to the eye, N is the unit normal, X and Y the tangent\n"
            "# and bitangent; all are unit vectors. x⁺ = max(x, 0); lit is N·L > 0, seen N·V > 0.\n"
            "# The engine adds A + Σ att · Li ⊙ c(L) over the lights: write c(L) in lighting().\n"
            "# Check it: shadelab grade THIS-FILE --against " +
            std::string(info.name) + "\n\n::begin parameters\n";
    for (const lighting::Parameter& p : lighting::parameters()) {
        if (lighting::modelReads(model, p.key)) {
            text += declaration(p, defaults) + "\n";
        }
    }
    text += "::end parameters\n\n::begin shader\n"
            "// A, the reflectance that the scene's ambient light Ia multiplies.\n"
            "vec3 ambient(vec3 V, vec3 N) {\n" +
            std::string(sheet->ambient) +
            "\n}\n\n"
            "// c(L) for one light.\n"
            "vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n";
    text += info.usesLights ? "    // TODO: c(L) of the formula above.\n"
                            : "    // Nothing to do: constant has no lights.\n";
    text += "    return vec3(0.0);\n}\n::end shader\n";
    return text;
}

} // namespace shadelab::grade
