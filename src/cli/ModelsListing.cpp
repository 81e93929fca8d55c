// SPDX-License-Identifier: MIT
// The text of `shadelab models` (see ModelsListing.h).

#include "cli/ModelsListing.h"

#include <cstdarg>
#include <cstdio>
#include <sstream>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::cli {
namespace {

// printf into a string: the listing's columns are printf's, and a test reads the text.
[[gnu::format(printf, 1, 2)]] std::string format(const char* pattern, ...) {
    char line[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(line, sizeof line, pattern, args);
    va_end(args);
    return line;
}

std::string colorText(const glm::vec3& c) {
    std::ostringstream out;
    if (c.r == c.g && c.g == c.b) {
        out << c.r;
    } else {
        out << "[" << c.r << ", " << c.g << ", " << c.b << "]";
    }
    return out.str();
}

std::string valueText(std::string_view key, const lighting::Material& m) {
    const lighting::Parameter& p = *lighting::findParameter(key);
    const glm::vec3 value = lighting::valueOf(p, m);
    switch (p.kind) {
    case lighting::ParameterKind::Colour:
        return colorText(value);
    case lighting::ParameterKind::Choice:
        return std::string(lighting::choiceName(p, m));
    case lighting::ParameterKind::Scalar:
        break;
    }
    std::ostringstream out;
    out << value.x;
    return out.str();
}

// Every row of the parameter table: its range, its default and what it means.
void listParameters(std::string& out) {
    out += "\nmaterial parameters (scene-file keys; defaults of LIGHTING.md):\n";
    const lighting::Material defaults;
    for (const lighting::Parameter& p : lighting::parameters()) {
        const std::string range = p.kind == lighting::ParameterKind::Choice
                                      ? "one of the names"
                                      : p.valid.describe(p.kind);
        out +=
            format("   %-13s = %-22s %-16s %s\n", std::string(p.key).c_str(),
                   valueText(p.key, defaults).c_str(), range.c_str(), std::string(p.doc).c_str());
    }
}

} // namespace

std::string modelsListing() {
    std::string out;
    const auto all = lighting::models();
    for (std::size_t id = 0; id < all.size(); ++id) {
        const lighting::ModelInfo& info = all[id];
        out += format("%zu  %-18s %s\n", id + 1, std::string(info.name).c_str(),
                      std::string(info.summary).c_str());
        std::string line;
        for (std::string_view parameter : info.parameters) {
            line += (line.empty() ? "" : ", ") + std::string(parameter) + " = " +
                    valueText(parameter, lighting::Material{}); // LIGHTING.md's defaults
        }
        out += format("   %-18s %s\n", "", line.c_str());
        // The preset, as what it changes from the defaults above (lighting::Preset).
        lighting::Material defaults;
        defaults.model = static_cast<lighting::ModelId>(id);
        const lighting::Material preset = lighting::withPreset(defaults);
        std::string changes;
        for (std::string_view parameter : info.parameters) {
            const std::string value = valueText(parameter, preset);
            if (value != valueText(parameter, defaults)) {
                changes += (changes.empty() ? "" : ", ") + std::string(parameter) + " = " + value;
            }
        }
        if (info.preset.ambient) {
            std::ostringstream ambient;
            ambient << *info.preset.ambient;
            changes +=
                (changes.empty() ? "" : ", ") + std::string("scene ambient = ") + ambient.str();
        }
        out += format("   %-18s --preset: %s\n", "",
                      changes.empty() ? "the defaults" : changes.c_str());
    }
    listParameters(out);
    out += "\nshading modes: flat (per face), gouraud (per vertex), phong (per fragment)\n";
    return out;
}

} // namespace shadelab::cli
