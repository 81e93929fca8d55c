// SPDX-License-Identifier: MIT
// Reading an MTL material's maps (see ModelMaps.h; the rules are docs/scene-format.md's
// "OBJ maps").

#include "scene/loader/ModelMaps.h"

#include <cstdio>
#include <memory>

#include "geometry/RegularFile.h"
#include "lighting/Parameters.h"
#include "scene/Text.h"
#include "scene/loader/ModelFiles.h"
#include "scene/loader/MtlImages.h"

namespace shadelab::scene::loader {
namespace {

using geometry::MtlMap;

std::string number(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", static_cast<double>(value));
    return text;
}

// What a map statement is drawn as, for its messages, and which options it reads.
struct MapKind {
    const char* drawnAs; // "its texture", "its normal map", ...
    bool scalar = false; // reads -imfchan (a scalar or bump map)
    bool bump = false;   // reads -bm
};

struct Decoded {
    std::shared_ptr<const Texture> texture;
    std::string key; // the file's, for the images made from it
};

class MapReader {
public:
    explicit MapReader(const MapSource& source) : s_(source) {}

    std::string where(const MtlMap& map) const {
        return "mesh file " + s_.model.shownName + ": material library " +
               inQuotes(printableWord(s_.library)) + ", line " + std::to_string(map.line);
    }

    // The image `map` names, or none (with a warning) where it is not in the model's folder.
    Decoded decode(const MtlMap& map, const MapKind& kind) const {
        warnOptions(map, kind);
        const std::filesystem::path file(map.file);
        const std::filesystem::path relative =
            file.has_root_path() ? file : std::filesystem::path(s_.library).parent_path() / file;
        const std::string what = where(map) + ": the image " + inQuotes(printableWord(map.file)) +
                                 " of " + printableWord(map.statement);
        ModelFile read;
        try {
            // An MTL's image is relative to the MTL, which lies inside the model's folder.
            read = readModelFile(s_.model.folder, s_.model.embedded, relative, maxAssetBytes);
        } catch (const geometry::FileReadError& error) {
            if (error.reason() == geometry::FileReadError::Reason::NotFound) {
                s_.warnOnce(what + " is not in the model's folder; the part is drawn without " +
                            kind.drawnAs + " (put the image beside the .mtl, or fix its name " +
                            "there)");
                return {};
            }
            s_.check.fail(s_.fileNode, what + " " + error.what());
        }
        return {s_.textures.decodeNamed(s_.check, s_.fileNode, read.key, read.bytes,
                                        printableWord(read.path.generic_string()), what),
                read.key};
    }

    // An image made from a decoded one, charged once and shared under `key`.
    std::shared_ptr<const Texture> made(const std::string& key, const std::string& label,
                                        const std::function<io::Image()>& make) const {
        if (auto known = s_.textures.find(key)) {
            return known;
        }
        io::Image image = make();
        s_.check.charge(s_.fileNode, Resource::Texels,
                        static_cast<std::uint64_t>(image.width()) *
                            static_cast<std::uint64_t>(image.height()));
        return s_.textures.adopt(key, Texture{label, std::move(image)});
    }

    static SurfaceTexture sampled(const MtlMap& map, std::shared_ptr<const Texture> texture) {
        SurfaceTexture t;
        t.texture = std::move(texture);
        t.sampling.wrap = map.clamp.value_or(false) ? TextureWrap::Clamp : TextureWrap::Repeat;
        return t;
    }

    // map_Bump, bump, norm: a colour image is a tangent-space normal map as it is; a grey one,
    // or any one with -imfchan, is a height map, made into normals.
    SurfaceTexture normal(const MtlMap& map) const {
        const Decoded d = decode(map, {"its normal map", true, true});
        if (!d.texture) {
            return {};
        }
        if (!map.channel && !isGrey(d.texture->image)) {
            return sampled(map, d.texture);
        }
        const char channel = map.channel.value_or('l');
        const bool clamp = map.clamp.value_or(false);
        const std::string key = d.key + "#normals-" + channel + (clamp ? "-clamp" : "");
        return sampled(map, made(key, d.texture->label + " (heights as normals)", [&] {
                           return normalsFromHeights(d.texture->image, channel, clamp);
                       }));
    }

    // map_Ns: a scalar map (the luminance unless -imfchan says) that multiplies Ns, the
    // exponent h, as the roughness map's red multiplies h (docs/lighting.md, "Maps").
    SurfaceTexture roughness(const MtlMap& map) const {
        const Decoded d = decode(map, {"its exponent map", true, false});
        if (!d.texture) {
            return {};
        }
        const char channel = map.channel.value_or('l');
        if (channel == 'l' && isGrey(d.texture->image)) {
            return sampled(map, d.texture); // red is the value already
        }
        return sampled(map, made(d.key + "#grey-" + channel, d.texture->label + " (one channel)",
                                 [&] { return greyOf(d.texture->image, channel); }));
    }

    // map_Kd with map_d: the texture's alpha is map_d's value (its alpha where it has one, else
    // its luminance, unless -imfchan says); map_d alone gives a white texture with that alpha.
    void colourAndAlpha(const geometry::MtlMaterial& mtl, FileMaps& out) const {
        const Decoded colour = mtl.mapKd ? decode(mtl.mapKd, {"its texture"}) : Decoded{};
        const Decoded alpha = mtl.mapD ? decode(mtl.mapD, {"its opacity map", true}) : Decoded{};
        out.colourImage = colour.texture != nullptr;
        out.alphaMap = alpha.texture != nullptr;
        if (!alpha.texture) {
            out.texture = colour.texture ? sampled(mtl.mapKd, colour.texture) : SurfaceTexture{};
            return;
        }
        const io::Image& a = alpha.texture->image;
        const char channel = mtl.mapD.channel.value_or(hasAlpha(a) ? 'm' : 'l');
        const bool clamp = mtl.mapD.clamp.value_or(false);
        const std::string suffix = std::string("#alpha-") + channel + (clamp ? "-clamp" : "");
        if (!colour.texture) {
            out.texture =
                sampled(mtl.mapD, made(alpha.key + suffix, alpha.texture->label, [&] {
                            io::Image white(a.width(), a.height(), io::Rgba{255, 255, 255, 255});
                            return withAlpha(white, a, channel, clamp);
                        }));
            return;
        }
        out.texture = sampled(
            mtl.mapKd, made(colour.key + "+" + alpha.key + suffix,
                            colour.texture->label + " with the opacity of " + alpha.texture->label,
                            [&] { return withAlpha(colour.texture->image, a, channel, clamp); }));
    }

private:
    // One warning a map for the options it has that are not drawn.
    void warnOptions(const MtlMap& map, const MapKind& kind) const {
        std::vector<std::string> left = map.ignored;
        if (map.bumpMultiplier && !kind.bump) {
            left.push_back("-bm " + number(*map.bumpMultiplier) + " (bump maps only)");
        }
        if (map.channel && (!kind.scalar || *map.channel == 'z')) {
            left.push_back(std::string("-imfchan ") + *map.channel +
                           (kind.scalar ? " (images have no z channel; the luminance is read)"
                                        : " (scalar maps only)"));
        }
        if (left.empty()) {
            return;
        }
        std::string options;
        for (const std::string& option : left) {
            options += (options.empty() ? "" : ", ") + printableWord(option);
        }
        s_.warnOnce(where(map) + ": " + printableWord(map.statement) + " has " + options +
                    ", which shadelab does not draw; the map is drawn without " +
                    (left.size() == 1 ? "it" : "them"));
    }

    const MapSource& s_;
};

} // namespace

FileMaps readModelMaps(const MapSource& source, const geometry::MtlMaterial& mtl) {
    MapReader reader(source);
    FileMaps out;
    reader.colourAndAlpha(mtl, out);
    if (mtl.mapKs) {
        out.maps.specular =
            MapReader::sampled(mtl.mapKs, reader.decode(mtl.mapKs, {"its specular map"}).texture);
    }
    if (mtl.mapNs) {
        out.maps.roughness = reader.roughness(mtl.mapNs);
    }
    if (mtl.bump) {
        if (mtl.bump.bumpMultiplier) {
            const float s = *mtl.bump.bumpMultiplier;
            const lighting::Parameter* p = lighting::findParameter("normalStrength");
            if (!p->valid.contains(s)) {
                source.check.fail(
                    source.fileNode,
                    reader.where(mtl.bump) + ": " + printableWord(mtl.bump.statement) + " -bm " +
                        number(s) + " is out of range for " + std::string(p->key) +
                        ", which must be " + p->valid.describe(p->kind) + "; fix the .mtl file");
            }
        }
        out.maps.normal = reader.normal(mtl.bump);
        if (out.maps.normal) {
            out.normalStrength = mtl.bump.bumpMultiplier;
        }
    }
    for (const MtlMap& map : mtl.replaced) {
        source.warnOnce(reader.where(map) + ": " + printableWord(map.statement) + " " +
                        inQuotes(printableWord(map.file)) +
                        " is not drawn: a later map of its kind (or a norm) replaces it");
    }
    return out;
}

} // namespace shadelab::scene::loader
