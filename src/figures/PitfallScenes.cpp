// SPDX-License-Identifier: MIT
#include "figures/PitfallScenes.h"

#include <stdexcept>
#include <string>

#include "scene/SceneLoader.h"

namespace shadelab::figures {
namespace {

struct EmbeddedFile {
    std::string_view name; // "depth-order.json"
    std::string_view text;
};

constexpr EmbeddedFile embeddedPitfallScenes[] = {
#include "EmbeddedPitfallScenes.inc"
};

} // namespace

scene::Scene pitfallScene(std::string_view name) {
    const std::string file = std::string(name) + ".json";
    for (const EmbeddedFile& embedded : embeddedPitfallScenes) {
        if (embedded.name == file) {
            return scene::parseScene(std::string(embedded.text), "scenes/pitfalls/" + file, ".");
        }
    }
    throw std::logic_error("no pitfall scene scenes/pitfalls/" + file);
}

} // namespace shadelab::figures
