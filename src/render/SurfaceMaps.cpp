// SPDX-License-Identifier: MIT
#include "render/SurfaceMaps.h"

#include "lighting/Maps.h"
#include "render/LightingProgram.h"
#include "render/TextureCache.h"

namespace shadelab::render {

std::uint8_t mapBitsOf(const scene::SurfaceMaterial& surface) {
    const scene::SurfaceMaps& maps = surface.maps;
    std::uint8_t bits = 0;
    if (surface.params.shading == lighting::Shading::Phong) {
        bits |= maps.normal ? mapBit::normal : 0;
        bits |= maps.specular ? mapBit::specular : 0;
        bits |= maps.roughness ? mapBit::roughness : 0;
        bits |= maps.occlusion ? mapBit::occlusion : 0;
    }
    bits |= maps.emissive ? mapBit::emissiveMap : 0;
    bits |= surface.params.emissive != glm::vec3(0.0f) ? mapBit::emission : 0;
    return bits;
}

// The lighting maps act in Phong shading only.
static std::uint8_t bitsIn(std::uint8_t bits, lighting::Shading shading) {
    return shading == lighting::Shading::Phong
               ? bits
               : static_cast<std::uint8_t>(bits & ~mapBit::lighting);
}

bool needsSurfaceUvs(std::uint8_t bits, lighting::Shading shading, bool textured) {
    return textured || (bitsIn(bits, shading) & (mapBit::lighting | mapBit::emissiveMap)) != 0;
}

std::string mapDefines(std::uint8_t bits, lighting::ModelId model, lighting::Shading shading,
                       bool textured) {
    std::string out;
    if (needsSurfaceUvs(bits, shading, textured)) {
        out += "#define SURFACE_UVS\n";
    }
    bits = bitsIn(bits, shading);
    if ((bits & mapBit::lighting) != 0) {
        out += "#define LIGHTING_MAPS\n";
    }
    if ((bits & mapBit::normal) != 0) {
        out += "#define NORMAL_MAP\n";
    }
    if ((bits & mapBit::specular) != 0) {
        out += "#define SPECULAR_MAP\n";
        if (lighting::specularMapTargetsF0(model)) {
            out += "#define SPECULAR_MAP_F0\n";
        }
    }
    if ((bits & mapBit::roughness) != 0) {
        out += "#define ROUGHNESS_MAP\n";
        // lighting::applyRoughnessMap, written out for this model.
        std::string apply;
        for (const lighting::RoughnessTarget& t : lighting::roughnessMapTargets(model)) {
            const std::string field = "m." + std::string(t.key);
            apply += t.positive ? field + " = max(" + field + " * g, " +
                                      std::to_string(lighting::minimumRoughness) + "); "
                                : field + " *= g; ";
        }
        out +=
            "#define APPLY_ROUGHNESS_MAP(m, g) " + (apply.empty() ? "" : "{ " + apply + "}") + "\n";
    }
    if ((bits & mapBit::occlusion) != 0) {
        out += "#define OCCLUSION_MAP\n";
    }
    if ((bits & mapBit::emissiveMap) != 0) {
        out += "#define EMISSIVE_MAP\n";
    }
    if ((bits & (mapBit::emission | mapBit::emissiveMap)) != 0) {
        out += "#define EMISSIVE\n";
    }
    return out;
}

std::uint8_t mapBitsDrawn(const scene::SurfaceMaterial& surface, bool mapsOn, lighting::Term term) {
    std::uint8_t bits = mapBitsOf(surface);
    bits = mapsOn ? bits : static_cast<std::uint8_t>(bits & mapBit::emission);
    if (!lighting::drawsTerm(term, lighting::Term::Emissive)) {
        bits &= static_cast<std::uint8_t>(~(mapBit::emission | mapBit::emissiveMap));
    }
    return bits;
}

void bindSurfaceMaps(LightingProgram& program, TextureCache& textures,
                     const scene::SurfaceMaterial& surface, std::uint8_t bits) {
    const scene::SurfaceMaps& maps = surface.maps;
    if ((bits & mapBit::normal) != 0) {
        program.bindMap(mapUnit::normal, textures.data(maps.normal));
    }
    if ((bits & mapBit::specular) != 0) {
        program.bindMap(mapUnit::specular, textures.surface(maps.specular));
    }
    if ((bits & mapBit::roughness) != 0) {
        program.bindMap(mapUnit::roughness, textures.data(maps.roughness));
    }
    if ((bits & mapBit::occlusion) != 0) {
        program.bindMap(mapUnit::occlusion, textures.data(maps.occlusion));
    }
    if ((bits & mapBit::emissiveMap) != 0) {
        program.bindMap(mapUnit::emissive, textures.surface(maps.emissive));
    }
    const bool mapUvs = (bits & (mapBit::lighting | mapBit::emissiveMap)) != 0;
    if (mapUvs && !surface.texture) {
        // The loader gives every map the material's one uvScale.
        const scene::SurfaceTexture& any = maps.normal      ? maps.normal
                                           : maps.specular  ? maps.specular
                                           : maps.roughness ? maps.roughness
                                           : maps.occlusion ? maps.occlusion
                                                            : maps.emissive;
        program.setUvScale(any.uvScale);
    }
}

} // namespace shadelab::render
