// SPDX-License-Identifier: MIT
// The default output file of a scene (see OutputName.h).

#include "scene/OutputName.h"

namespace shadelab::scene {

std::string outputStem(std::string_view sceneName) {
    std::string stem;
    for (const char c : sceneName) {
        if (stem.size() >= maxOutputStemBytes) {
            break;
        }
        const auto u = static_cast<unsigned char>(c);
        if ((u & 0xC0) == 0x80) {
            continue; // a UTF-8 continuation byte: its character already gave one '_'
        }
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                          (c >= '0' && c <= '9') || c == '-' || c == '_' ||
                          (c == '.' && !stem.empty());
        stem += safe ? c : '_';
    }
    return stem.empty() ? std::string("scene") : stem;
}

std::string defaultOutputName(std::string_view sceneName, std::string_view extension) {
    return outputStem(sceneName) + std::string(extension);
}

} // namespace shadelab::scene
