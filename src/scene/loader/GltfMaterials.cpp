// SPDX-License-Identifier: MIT
// A glTF model's materials as shadelab materials (see GltfMaterials.h; the rules and why are
// in docs/lighting.md, "glTF materials").

#include "scene/loader/GltfMaterials.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lighting/Parameters.h"
#include "lighting/Registry.h"
#include "scene/Text.h"

namespace shadelab::scene::loader {
namespace {

using geometry::GltfMaterial;
using geometry::GltfTextureRef;

// glTF's sampler numbers (the WebGL enums) as shadelab's sampling.
Sampling samplingOf(const GltfTextureRef& ref) {
    Sampling s;
    if (ref.magFilter == 9728) { // NEAREST
        s.filter = TextureFilter::Nearest;
    } else if (ref.minFilter == 9728 || ref.minFilter == 9729) { // no mipmaps asked for
        s.filter = TextureFilter::Linear;
    }
    if (ref.wrapS == 33071) {
        s.wrap = TextureWrap::Clamp;
    } else if (ref.wrapS == 33648) {
        s.wrap = TextureWrap::Mirror;
    }
    return s;
}

struct MaterialContext {
    const Validator& check;
    const Node& fileNode;
    const FileModel& model;
    TextureReader& textures;
    const std::function<void(const std::string&)>& warnOnce;

    std::string key(int image, const char* what) const {
        return model.key + "#image" + std::to_string(image) + what;
    }

    // The decoded image of `ref`, or none where the file's image was not found.
    std::shared_ptr<const Texture> image(const GltfTextureRef& ref, const std::string& where) {
        const geometry::GltfImage& image =
            model.gltf->model.images[static_cast<std::size_t>(ref.image)];
        if (image.bytes.empty()) {
            return nullptr; // the loader has said so
        }
        if (ref.texCoord != 0) {
            warnOnce("mesh file " + model.shownName + ": " + where + " uses TEXCOORD_" +
                     std::to_string(ref.texCoord) +
                     "; shadelab reads TEXCOORD_0 only, so it is "
                     "drawn with those uvs");
        }
        return textures.decodeNamed(check, fileNode, key(ref.image, ""), image.bytes,
                                    printableWord(image.name),
                                    "mesh file " + model.shownName + ": the image of " + where);
    }

    SurfaceTexture texture(const GltfTextureRef& ref, const std::string& where) {
        SurfaceTexture t;
        if (ref) {
            t.texture = image(ref, where);
            t.sampling = samplingOf(ref);
        }
        return t;
    }

    // glTF's metallic-roughness image holds r in green and metallic in blue. shadelab's
    // roughness map multiplies m by its red, and m = r^2: so the map made here has red = G^2.
    // Per-texel metallic has no map to go to; the image's mean blue scales the factor.
    SurfaceTexture roughness(const GltfTextureRef& ref, const std::string& where, float& metallic) {
        SurfaceTexture t;
        const std::shared_ptr<const Texture> source = ref ? image(ref, where) : nullptr;
        if (!source) {
            return t;
        }
        const io::Image& in = source->image;
        double blue = 0.0;
        for (int y = 0; y < in.height(); ++y) {
            for (int x = 0; x < in.width(); ++x) {
                blue += in.at(x, y).b / 255.0;
            }
        }
        const double texels = static_cast<double>(in.width()) * in.height();
        metallic *= static_cast<float>(texels > 0 ? blue / texels : 1.0);
        t.sampling = samplingOf(ref);
        if (auto known = textures.find(key(ref.image, "#roughness"))) {
            t.texture = known;
            return t;
        }
        check.charge(fileNode, Resource::Texels, static_cast<std::uint64_t>(texels));
        io::Image out(in.width(), in.height());
        for (int y = 0; y < in.height(); ++y) {
            for (int x = 0; x < in.width(); ++x) {
                const double g = in.at(x, y).g / 255.0;
                const auto red = static_cast<std::uint8_t>(std::lround(g * g * 255.0));
                out.set(x, y, {red, red, red, 255});
            }
        }
        t.texture = textures.adopt(key(ref.image, "#roughness"),
                                   Texture{source->label + " (roughness squared)", std::move(out)});
        return t;
    }
};

std::string number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
    return text;
}

} // namespace

std::vector<SurfaceMaterial>
readGltfMaterials(const Validator& check, const Node& fileNode, const FileModel& model,
                  const SurfaceMaterial& base, TextureReader& textures,
                  const std::function<void(const std::string&)>& warnOnce) {
    MaterialContext context{check, fileNode, model, textures, warnOnce};
    const lighting::ModelId cookTorrance = *lighting::findModel("cook-torrance");
    std::vector<SurfaceMaterial> out;
    const auto& materials = model.gltf->model.materials;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        const GltfMaterial& g = materials[i];
        const std::string where =
            "materials[" + std::to_string(i) + "]" +
            (g.name.empty() ? std::string() : " (" + inQuotes(printableWord(g.name)) + ")");
        SurfaceMaterial m{base.params, {}, {}};
        lighting::Material& p = m.params;
        p.model = cookTorrance;
        p.distribution = lighting::Distribution::Ggx;
        const glm::vec3 baseColor = glm::clamp(glm::vec3(g.baseColor), 0.0f, 1.0f);
        float metallic = g.metallic;
        m.maps.roughness = context.roughness(g.metallicRoughnessTexture, where, metallic);
        p.rd = baseColor * (1.0f - metallic);
        p.f0 = glm::mix(glm::vec3(0.04f), baseColor, metallic);
        p.rs = glm::vec3(1.0f);
        // glTF has no ambient term (a viewer adds image-based light); the scene's ambient
        // lights the surface by its base colour, metal or not, so a metal is not black there.
        p.ra = baseColor;
        // glTF's alpha is r^2, and LIGHTING.md's GGX takes m as its alpha; m must be > 0.
        p.roughness = std::max(g.roughness * g.roughness, 1e-3f);
        p.emissive = glm::max(g.emissive, 0.0f);
        m.texture = context.texture(g.baseColorTexture, where);
        m.maps.normal = context.texture(g.normalTexture, where);
        if (m.maps.normal) {
            p.normalStrength = std::clamp(g.normalTexture.scale, 0.0f, 8.0f);
        }
        m.maps.occlusion = context.texture(g.occlusionTexture, where);
        if (m.maps.occlusion && g.occlusionTexture.scale != 1.0f) {
            warnOnce("mesh file " + model.shownName + ": " + where +
                     " has an occlusion strength "
                     "of " +
                     number(g.occlusionTexture.scale) +
                     "; shadelab draws the map at full "
                     "strength");
        }
        m.maps.emissive = context.texture(g.emissiveTexture, where);
        if (m.maps.emissive && p.emissive == glm::vec3(0.0f)) {
            // The specification multiplies the image by the factor, whose default is 0.
            m.maps.emissive = {};
        }
        // glTF's alpha is the base colour's alpha times its texture's (docs/lighting.md,
        // "Transparency"): opacity is the factor, and the modes are the same three.
        p.opacity = std::clamp(g.baseColor.a, 0.0f, 1.0f);
        p.alphaCutoff = std::clamp(g.alphaCutoff, 0.0f, 1.0f);
        p.alphaMode = g.alphaMode == "BLEND"  ? lighting::AlphaMode::Blend
                      : g.alphaMode == "MASK" ? lighting::AlphaMode::Mask
                                              : lighting::AlphaMode::Opaque;
        if (p.alphaMode == lighting::AlphaMode::Opaque) {
            p.opacity = 1.0f; // the specification: an opaque material ignores alpha
        }
        out.push_back(std::move(m));
    }
    return out;
}

} // namespace shadelab::scene::loader
