#include "figures/MaterialOptions.h"

#include <cstdio>
#include <functional>
#include <stdexcept>

#include "lighting/Registry.h"

namespace shadelab::figures {
namespace {

enum class Kind { Colour, Number, Distribution };

struct Parameter {
    const char* key;
    Kind kind;
    double min;
    bool minExclusive;
    double max;
    const char* allowed; // for the error message
    std::function<void(lighting::Material&, const glm::vec3&)> set;
    std::function<std::string(const lighting::Material&)> show;
};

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

constexpr double unbounded = 1e30;

const std::vector<Parameter>& parameters() {
    using M = lighting::Material;
    using V = glm::vec3;
    static const std::vector<Parameter> table{
        {"rd", Kind::Colour, 0, false, unbounded, "each >= 0", [](M& m, const V& v) { m.rd = v; },
         [](const M& m) { return fmt(m.rd); }},
        {"rs", Kind::Colour, 0, false, unbounded, "each >= 0", [](M& m, const V& v) { m.rs = v; },
         [](const M& m) { return fmt(m.rs); }},
        {"h", Kind::Number, 0, false, unbounded, ">= 0", [](M& m, const V& v) { m.h = v.x; },
         [](const M& m) { return fmt(m.h); }},
        {"roughness", Kind::Number, 0, true, 1, "> 0 and <= 1",
         [](M& m, const V& v) { m.roughness = v.x; }, [](const M& m) { return fmt(m.roughness); }},
        {"f0", Kind::Colour, 0, false, 1, "each in [0, 1]", [](M& m, const V& v) { m.f0 = v; },
         [](const M& m) { return fmt(m.f0); }},
        {"distribution", Kind::Distribution, 0, false, 0, "beckmann or ggx",
         [](M& m, const V& v) {
             m.distribution =
                 v.x > 0.5f ? lighting::Distribution::Ggx : lighting::Distribution::Beckmann;
         },
         [](const M& m) { return std::string(lighting::distributionName(m.distribution)); }},
        {"smoothness", Kind::Number, 0, false, 1, "in [0, 1]",
         [](M& m, const V& v) { m.smoothness = v.x; },
         [](const M& m) { return fmt(m.smoothness); }},
        {"metalness", Kind::Number, 0, false, 1, "in [0, 1]",
         [](M& m, const V& v) { m.metalness = v.x; }, [](const M& m) { return fmt(m.metalness); }},
        {"transparency", Kind::Number, 0, false, 1, "in [0, 1]",
         [](M& m, const V& v) { m.transparency = v.x; },
         [](const M& m) { return fmt(m.transparency); }},
        {"alphaX", Kind::Number, 0, true, unbounded, "> 0",
         [](M& m, const V& v) { m.alphaX = v.x; }, [](const M& m) { return fmt(m.alphaX); }},
        {"alphaY", Kind::Number, 0, true, unbounded, "> 0",
         [](M& m, const V& v) { m.alphaY = v.x; }, [](const M& m) { return fmt(m.alphaY); }},
        {"nu", Kind::Number, 0, false, unbounded, ">= 0", [](M& m, const V& v) { m.nu = v.x; },
         [](const M& m) { return fmt(m.nu); }},
        {"nv", Kind::Number, 0, false, unbounded, ">= 0", [](M& m, const V& v) { m.nv = v.x; },
         [](const M& m) { return fmt(m.nv); }},
    };
    return table;
}

bool inRange(const Parameter& p, double v) {
    return (p.minExclusive ? v > p.min : v >= p.min) && v <= p.max;
}

} // namespace

std::vector<cli::OptionSpec> materialOptions() {
    std::vector<cli::OptionSpec> options;
    for (const Parameter& p : parameters()) {
        options.push_back({std::string("--") + p.key, "", true});
    }
    return options;
}

static const Parameter* findParameter(const std::string& key) {
    for (const Parameter& p : parameters()) {
        if (key == p.key) {
            return &p;
        }
    }
    return nullptr;
}

MaterialEdit parseParameterEdit(const std::string& key, const std::string& text,
                                const std::string& option) {
    const Parameter* found = findParameter(key);
    if (!found) {
        throw std::logic_error("parseParameterEdit: no parameter " + key);
    }
    const Parameter& p = *found;
    const std::string prefix = option + " '" + text + "' ";
    glm::vec3 value(0.0f);
    if (p.kind == Kind::Distribution) {
        const auto d = lighting::findDistribution(text);
        if (!d) {
            throw cli::UsageError(prefix + "is not a distribution; use beckmann or ggx");
        }
        value.x = *d == lighting::Distribution::Ggx ? 1.0f : 0.0f;
    } else {
        const std::vector<std::string> items = cli::splitList(text, option);
        const bool colour = p.kind == Kind::Colour;
        if (items.size() != 1 && !(colour && items.size() == 3)) {
            throw cli::UsageError(prefix + (colour
                                                ? "must be one number (a grey) or three, e.g. " +
                                                      option + " 0.5 or " + option + " 0.8,0.4,0.1"
                                                : "must be one number, e.g. " + option + " " +
                                                      p.show(lighting::Material{})));
        }
        for (std::size_t i = 0; i < 3; ++i) {
            const double v = cli::parseNumber(items[items.size() == 1 ? 0 : i], option);
            if (!inRange(p, v)) {
                throw cli::UsageError(prefix + "is out of range; " + p.key + " must be " +
                                      p.allowed);
            }
            value[static_cast<glm::length_t>(i)] = static_cast<float>(v);
        }
    }
    return [set = p.set, value](lighting::Material& m) { set(m, value); };
}

bool isMaterialParameter(const std::string& key) {
    return findParameter(key) != nullptr;
}

std::vector<std::string> materialParameterNames() {
    std::vector<std::string> names;
    for (const Parameter& p : parameters()) {
        names.emplace_back(p.key);
    }
    return names;
}

MaterialEdit parseMaterialEdit(const cli::Arguments& parsed) {
    std::vector<MaterialEdit> edits;
    for (const Parameter& p : parameters()) {
        const std::string option = std::string("--") + p.key;
        if (const auto text = parsed.value(option)) {
            edits.push_back(parseParameterEdit(p.key, *text, option));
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
        if (const Parameter* p = findParameter(std::string(key))) {
            // A parameter whose default is 0 and that is still 0 is a feature left off
            // (Strauss's metalness, transparency): naming it only crowds the caption.
            const lighting::Material defaults;
            if (p->show(material) == "0" && p->show(defaults) == "0") {
                continue;
            }
            // "beckmann" says what "distribution beckmann" says, in a third of the caption.
            const std::string name = key == "distribution" ? "" : std::string(key) + " ";
            text += (text.empty() ? "" : ", ") + name + p->show(material);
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
        for (const Parameter& p : parameters()) {
            if (key == p.key) {
                text += (text.empty() ? "" : ", ") + std::string(key) + " " + p.show(material);
            }
        }
    }
    return text;
}

} // namespace shadelab::figures
