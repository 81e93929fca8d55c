// SPDX-License-Identifier: MIT
#include "render/MaterialBlock.h"

#include <cstdint>
#include <cstring>

#include "lighting/Parameters.h"

namespace shadelab::render {
namespace {

using lighting::ParameterKind;

std::size_t alignUp(std::size_t offset, std::size_t alignment) {
    return (offset + alignment - 1) / alignment * alignment;
}

MaterialBlockLayout computeLayout() {
    MaterialBlockLayout layout;
    std::size_t offset = 0;
    for (const lighting::Parameter& p : lighting::parameters()) {
        const bool colour = p.kind == ParameterKind::Colour;
        offset = alignUp(offset, colour ? 16 : 4);
        layout.offsets.push_back(offset);
        offset += colour ? 12 : 4;
    }
    layout.sizeInBytes = alignUp(offset, 16);
    return layout;
}

const char* glslType(ParameterKind kind) {
    switch (kind) {
    case ParameterKind::Colour:
        return "vec3";
    case ParameterKind::Scalar:
        return "float";
    case ParameterKind::Choice:
        return "int";
    }
    return "float";
}

} // namespace

const MaterialBlockLayout& materialBlockLayout() {
    static const MaterialBlockLayout layout = computeLayout();
    return layout;
}

std::vector<std::byte> packMaterial(const lighting::Material& material) {
    const MaterialBlockLayout& layout = materialBlockLayout();
    std::vector<std::byte> bytes(layout.sizeInBytes);
    const auto rows = lighting::parameters();
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const glm::vec3 value = lighting::valueOf(rows[i], material);
        std::byte* at = bytes.data() + layout.offsets[i];
        switch (rows[i].kind) {
        case ParameterKind::Colour:
            std::memcpy(at, &value, sizeof(float) * 3);
            break;
        case ParameterKind::Scalar:
            std::memcpy(at, &value.x, sizeof(float));
            break;
        case ParameterKind::Choice: {
            const auto index = static_cast<std::int32_t>(value.x);
            std::memcpy(at, &index, sizeof index);
            break;
        }
        }
    }
    return bytes;
}

std::string materialBlockGlsl() {
    std::string text = "// Written by render/MaterialBlock.cpp from lighting/Parameters.cpp.\n"
                       "struct MaterialParams {\n";
    for (const lighting::Parameter& p : lighting::parameters()) {
        text += "    " + std::string(glslType(p.kind)) + " " + std::string(p.key) + ";";
        if (p.kind == ParameterKind::Choice) {
            text += " //";
            for (std::size_t i = 0; i < p.choices.size(); ++i) {
                text += " " + std::to_string(i) + " = " + std::string(p.choices[i]);
            }
        }
        text += "\n";
    }
    text += "};\n"
            "layout(std140) uniform MaterialBlock {\n"
            "    MaterialParams uMaterial;\n"
            "};\n";
    return text;
}

} // namespace shadelab::render
