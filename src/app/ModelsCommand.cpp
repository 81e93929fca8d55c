// shadelab models: every lighting model with its parameters and their defaults.

#include <cstdio>
#include <sstream>
#include <string>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "lighting/Registry.h"

namespace shadelab::app {
namespace {

std::string colorText(const glm::vec3& c) {
    std::ostringstream out;
    if (c.r == c.g && c.g == c.b) {
        out << c.r;
    } else {
        out << "[" << c.r << ", " << c.g << ", " << c.b << "]";
    }
    return out.str();
}

std::string valueOf(std::string_view parameter, const lighting::Material& m) {
    std::ostringstream out;
    if (parameter == "ra")
        return colorText(m.ra);
    if (parameter == "rd")
        return colorText(m.rd);
    if (parameter == "rs")
        return colorText(m.rs);
    if (parameter == "f0")
        return colorText(m.f0);
    if (parameter == "distribution")
        return std::string(lighting::distributionName(m.distribution));
    const std::pair<std::string_view, float> scalars[] = {{"h", m.h},
                                                          {"roughness", m.roughness},
                                                          {"smoothness", m.smoothness},
                                                          {"metalness", m.metalness},
                                                          {"transparency", m.transparency},
                                                          {"alphaX", m.alphaX},
                                                          {"alphaY", m.alphaY},
                                                          {"nu", m.nu},
                                                          {"nv", m.nv}};
    for (const auto& [name, value] : scalars) {
        if (name == parameter) {
            out << value;
        }
    }
    return out.str();
}

} // namespace

int modelsCommand(const Args& args) {
    const cli::Arguments parsed("models", args, {}, 0);
    if (parsed.wantsHelp()) {
        std::puts("usage: shadelab models\n\nLists the lighting models, what each computes, and "
                  "the material parameters it reads with their defaults. Use a name with "
                  "'render --model' or in a scene file's \"model\" key.");
        return 0;
    }
    const auto all = lighting::models();
    for (std::size_t id = 0; id < all.size(); ++id) {
        const lighting::ModelInfo& info = all[id];
        std::printf("%zu  %-18s %s\n", id + 1, std::string(info.name).c_str(),
                    std::string(info.summary).c_str());
        std::string line;
        for (std::string_view parameter : info.parameters) {
            line += (line.empty() ? "" : ", ") + std::string(parameter) + " = " +
                    valueOf(parameter, lighting::Material{}); // LIGHTING.md's defaults
        }
        std::printf("   %-18s %s\n", "", line.c_str());
        // The preset, as what it changes from the defaults above (lighting::Preset).
        lighting::Material defaults;
        defaults.model = static_cast<lighting::ModelId>(id);
        const lighting::Material preset = lighting::withPreset(defaults);
        std::string changes;
        for (std::string_view parameter : info.parameters) {
            const std::string value = valueOf(parameter, preset);
            if (value != valueOf(parameter, defaults)) {
                changes += (changes.empty() ? "" : ", ") + std::string(parameter) + " = " + value;
            }
        }
        if (info.preset.ambient) {
            std::ostringstream ambient;
            ambient << *info.preset.ambient;
            changes +=
                (changes.empty() ? "" : ", ") + std::string("scene ambient = ") + ambient.str();
        }
        std::printf("   %-18s --preset: %s\n", "",
                    changes.empty() ? "the defaults" : changes.c_str());
    }
    std::puts("\nshading modes: flat (per face), gouraud (per vertex), phong (per fragment)");
    return 0;
}

} // namespace shadelab::app
