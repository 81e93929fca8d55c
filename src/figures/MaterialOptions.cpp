// SPDX-License-Identifier: MIT
#include "figures/MaterialOptions.h"

#include <cstdio>
#include <functional>
#include <stdexcept>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"

namespace shadelab::figures {
namespace {

using lighting::Parameter;
using lighting::ParameterKind;

std::string fmt(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

std::string fmt(const glm::vec3& c) {
    if (c.r == c.g && c.g == c.b) {
        return fmt(c.r);
    }
    return "(" + fmt(c.r) + ", " + fmt(c.g) + ", " + fmt(c.b) + ")";
}

// A value as a caption shows it: "0.5", "(0.385, 0.647, 0.812)", "ggx".
std::string show(const Parameter& p, const lighting::Material& m) {
    switch (p.kind) {
    case ParameterKind::Colour:
        return fmt(lighting::valueOf(p, m));
    case ParameterKind::Scalar:
        return fmt(lighting::valueOf(p, m).x);
    case ParameterKind::Choice:
        return std::string(lighting::choiceName(p, m));
    }
    return {};
}

} // namespace

std::vector<cli::OptionSpec> materialOptions() {
    std::vector<cli::OptionSpec> options;
    for (const Parameter& p : lighting::parameters()) {
        options.push_back({"--" + std::string(p.key), "", true});
    }
    return options;
}

std::string materialOptionsHelp() {
    std::string text, line = " ";
    for (const Parameter& p : lighting::parameters()) {
        const std::string option = " --" + std::string(p.key) + ",";
        if (line.size() + option.size() > 90) {
            text += line + "\n";
            line = " ";
        }
        line += option;
    }
    line.pop_back(); // the last comma
    return text + line + "\n";
}

MaterialEdit parseParameterEdit(const std::string& key, const std::string& text,
                                const std::string& option) {
    const Parameter* found = lighting::findParameter(key);
    if (!found) {
        throw std::logic_error("parseParameterEdit: no parameter " + key);
    }
    const Parameter& p = *found;
    const std::string prefix = option + " '" + text + "' ";
    glm::vec3 value(0.0f);
    if (p.kind == ParameterKind::Choice) {
        const auto index = lighting::findChoice(p, text);
        if (!index) {
            std::string names;
            for (const std::string_view name : p.choices) {
                names += (names.empty() ? "" : " or ") + std::string(name);
            }
            throw cli::UsageError(prefix + "is not a " + std::string(p.key) + "; use " + names);
        }
        value = glm::vec3(static_cast<float>(*index));
    } else {
        const std::vector<std::string> items = cli::splitList(text, option);
        const bool colour = p.kind == ParameterKind::Colour;
        if (items.size() != 1 && !(colour && items.size() == 3)) {
            throw cli::UsageError(prefix + (colour
                                                ? "must be one number (a grey) or three, e.g. " +
                                                      option + " 0.5 or " + option + " 0.8,0.4,0.1"
                                                : "must be one number, e.g. " + option + " " +
                                                      show(p, lighting::Material{})));
        }
        for (std::size_t i = 0; i < 3; ++i) {
            const double v = cli::parseNumber(items[items.size() == 1 ? 0 : i], option);
            if (!p.valid.contains(v)) {
                throw cli::UsageError(prefix + "is out of range; " + std::string(p.key) +
                                      " must be " + p.valid.describe(p.kind));
            }
            value[static_cast<glm::length_t>(i)] = static_cast<float>(v);
        }
    }
    return [&p, value](lighting::Material& m) { lighting::setValue(p, m, value); };
}

bool isMaterialParameter(const std::string& key) {
    return lighting::findParameter(key) != nullptr;
}

std::vector<std::string> materialParameterNames() {
    std::vector<std::string> names;
    for (const Parameter& p : lighting::parameters()) {
        names.emplace_back(p.key);
    }
    return names;
}

MaterialEdit parseMaterialEdit(const cli::Arguments& parsed) {
    std::vector<MaterialEdit> edits;
    for (const Parameter& p : lighting::parameters()) {
        const std::string option = "--" + std::string(p.key);
        if (const auto text = parsed.value(option)) {
            edits.push_back(parseParameterEdit(std::string(p.key), *text, option));
        }
    }
    return [edits](lighting::Material& m) {
        for (const MaterialEdit& edit : edits) {
            edit(m);
        }
    };
}

lighting::Material parseMaterialOptions(const cli::Arguments& parsed) {
    lighting::Material material;
    parseMaterialEdit(parsed)(material);
    return material;
}

std::string describeKeyParameters(lighting::ModelId model, const lighting::Material& material) {
    std::string text;
    for (const std::string_view key : lighting::model(model).parameters) {
        if (key == "ra" || key == "rd") {
            continue;
        }
        if (const Parameter* p = lighting::findParameter(key)) {
            // A parameter whose default is 0 and that is still 0 is a feature left off
            // (Strauss's metalness, transparency): naming it only crowds the caption.
            const lighting::Material defaults;
            if (show(*p, material) == "0" && show(*p, defaults) == "0") {
                continue;
            }
            // "beckmann" says what "distribution beckmann" says, in a third of the caption.
            const std::string name = key == "distribution" ? "" : std::string(key) + " ";
            text += (text.empty() ? "" : ", ") + name + show(*p, material);
        }
    }
    return text;
}

std::string describeColour(const glm::vec3& colour) {
    return fmt(colour);
}

std::string describeParameters(lighting::ModelId model, const lighting::Material& material) {
    std::string text;
    for (const std::string_view key : lighting::model(model).parameters) {
        if (key == "ra" || key == "rd" || key == "rs") {
            continue; // colours make legends long; the subtitle names them once
        }
        if (const Parameter* p = lighting::findParameter(key)) {
            text += (text.empty() ? "" : ", ") + std::string(key) + " " + show(*p, material);
        }
    }
    return text;
}

} // namespace shadelab::figures
