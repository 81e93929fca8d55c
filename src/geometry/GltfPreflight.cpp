// SPDX-License-Identifier: MIT
// The glTF JSON looked at before tinygltf (see GltfPreflight.h).

#include "geometry/GltfPreflight.h"

#include <cstring>
#include <map>
#include <string_view>

#include <nlohmann/json.hpp>

#include "geometry/GltfModel.h"

namespace shadelab::geometry::gltf {
namespace {

using nlohmann::json;

std::string indexed(const char* list, std::size_t i) {
    return std::string(list) + "[" + std::to_string(i) + "]";
}

// What each extension that shadelab cannot do without is, in a user's words.
std::string describeExtension(const std::string& name) {
    static const std::map<std::string, std::string> known{
        {"KHR_draco_mesh_compression", "Draco-compressed meshes"},
        {"EXT_meshopt_compression", "meshoptimizer-compressed buffers"},
        {"KHR_mesh_quantization", "quantized vertex attributes"},
        {"KHR_texture_basisu", "KTX2 / Basis Universal textures"},
        {"EXT_texture_webp", "WebP textures"},
        {"KHR_texture_transform", "texture transforms"},
        {"KHR_materials_pbrSpecularGlossiness", "specular-glossiness materials"},
    };
    const auto it = known.find(name);
    return it == known.end() ? name : name + " (" + it->second + ")";
}

const json* member(const json& object, const char* key) {
    if (!object.is_object()) {
        return nullptr;
    }
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

std::string lower(std::string text) {
    for (char& c : text) {
        c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
    return text;
}

// "image/webp" -> "a WebP image"; what shadelab decodes is PNG and JPEG.
std::string imageTypeName(const std::string& mime) {
    static const std::map<std::string, std::string> names{
        {"image/webp", "WebP"}, {"image/ktx2", "KTX2"}, {"image/vnd-ms.dds", "DDS"},
        {"image/gif", "GIF"},   {"image/bmp", "BMP"},   {"image/avif", "AVIF"},
        {"image/x-exr", "EXR"}, {"image/tiff", "TIFF"}, {"image/svg+xml", "SVG"}};
    const auto it = names.find(lower(mime));
    return it == names.end() ? "'" + mime.substr(0, 64) + "'" : it->second;
}

bool decodable(const std::string& mime) {
    const std::string m = lower(mime);
    return m == "image/png" || m == "image/jpeg" || m == "image/jpg";
}

// The media type a file name implies, for the common image extensions; "" when unknown.
std::string mimeOfName(const std::string& uri) {
    const std::string name = lower(uri.substr(0, uri.find_first_of("?#")));
    for (const auto& [ext, mime] : std::map<std::string, std::string>{{".webp", "image/webp"},
                                                                      {".ktx2", "image/ktx2"},
                                                                      {".dds", "image/vnd-ms.dds"},
                                                                      {".gif", "image/gif"},
                                                                      {".bmp", "image/bmp"}}) {
        if (name.size() > ext.size() &&
            name.compare(name.size() - ext.size(), ext.size(), ext) == 0) {
            return mime;
        }
    }
    return "";
}

struct DataUri {
    std::string mime;
    std::size_t decodedBytes = 0;
};

// "data:[type][;params];base64,payload", checked as tinygltf will decode it; throws naming what
// is wrong. Only base64 is read (RFC 2397's percent-encoded form is not).
DataUri checkDataUri(const std::string& uri, const std::string& where) {
    const std::size_t comma = uri.find(',');
    const std::string fix = "; write it as data:application/octet-stream;base64,<base64 bytes> "
                            "(or data:image/png;base64,... for an image)";
    if (comma == std::string::npos) {
        throw GltfError(where + ".uri: the data: URI is malformed: it has no ',' before its data" +
                        fix);
    }
    const std::string header = uri.substr(5, comma - 5);
    if (header.size() < 7 || header.compare(header.size() - 7, 7, ";base64") != 0) {
        throw GltfError(where +
                        ".uri: the data: URI is malformed: it is not base64-encoded "
                        "(no ';base64' before the ','), the only form glTF writes" +
                        fix);
    }
    const std::string_view payload(uri.data() + comma + 1, uri.size() - comma - 1);
    std::size_t padding = 0;
    for (std::size_t i = 0; i < payload.size(); ++i) {
        const char c = payload[i];
        const bool base64 = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                            (c >= '0' && c <= '9') || c == '+' || c == '/';
        if (c == '=' && i + 2 >= payload.size()) {
            ++padding;
            continue;
        }
        if (!base64 || padding > 0) {
            throw GltfError(where + ".uri: the data: URI is malformed: character " +
                            std::to_string(comma + 2 + i) + " of it is not base64" + fix);
        }
    }
    if (payload.size() % 4 != 0) {
        throw GltfError(where + ".uri: the data: URI is malformed: its base64 data is " +
                        std::to_string(payload.size()) +
                        " characters, not a multiple of 4 (cut short?)" + fix);
    }
    return {header.substr(0, header.find(';')), payload.size() / 4 * 3 - padding};
}

void checkRequired(const json& root) {
    const json* required = member(root, "extensionsRequired");
    if (required == nullptr || !required->is_array()) {
        return;
    }
    for (const json& name : *required) {
        if (name.is_string() && name.get<std::string>() != "KHR_lights_punctual") {
            throw GltfError("it requires the extension " +
                            describeExtension(name.get<std::string>()) +
                            ", which shadelab does not read; export the model without it");
        }
    }
}

// A buffer whose data: URI tinygltf would refuse for its media type alone is given the one it
// reads; one without uri in a .gltf is given none (3 zero bytes) so that only what reads it fails.
bool fixBuffers(json& root, bool binary) {
    json* buffers = root.is_object() && root.contains("buffers") ? &root["buffers"] : nullptr;
    if (buffers == nullptr || !buffers->is_array()) {
        return false;
    }
    bool changed = false;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
        json& buffer = (*buffers)[i];
        const json* uri = member(buffer, "uri");
        if (uri == nullptr && !binary && buffer.is_object()) {
            // tinygltf decodes no empty data: URI; 3 zero bytes stand for "no data".
            buffer["uri"] = "data:application/octet-stream;base64,AAAA";
            buffer["byteLength"] = 3;
            changed = true;
            continue;
        }
        if (uri == nullptr || !uri->is_string() || uri->get<std::string>().rfind("data:", 0) != 0) {
            continue;
        }
        const std::string text = uri->get<std::string>();
        const DataUri data = checkDataUri(text, indexed("buffers", i));
        if (data.mime != "application/octet-stream" && data.mime != "application/gltf-buffer") {
            buffer["uri"] =
                "data:application/octet-stream;base64," + text.substr(text.find(',') + 1);
            changed = true;
        }
    }
    return changed;
}

// Images: a data: URI checked; a type not decoded refused where a texture draws from it (its
// `source`), and skipped where none does (an extension's alternative, an unused image).
bool checkImages(json& root, Preflight& out) {
    const json* images = member(root, "images");
    if (images == nullptr || !images->is_array()) {
        return false;
    }
    std::set<std::size_t> sources;
    if (const json* textures = member(root, "textures"); textures && textures->is_array()) {
        for (const json& texture : *textures) {
            if (const json* s = member(texture, "source"); s && s->is_number_unsigned()) {
                sources.insert(s->get<std::size_t>());
            }
        }
    }
    bool changed = false;
    for (std::size_t i = 0; i < images->size(); ++i) {
        json& image = root["images"][i];
        std::string mime;
        if (const json* m = member(image, "mimeType"); m && m->is_string()) {
            mime = m->get<std::string>();
        }
        const json* uri = member(image, "uri");
        if (uri != nullptr && uri->is_string()) {
            const std::string text = uri->get<std::string>();
            mime = text.rfind("data:", 0) == 0 ? checkDataUri(text, indexed("images", i)).mime
                   : mime.empty()              ? mimeOfName(text)
                                               : mime;
        }
        if (mime.empty() || decodable(mime)) {
            continue;
        }
        if (sources.count(i) != 0) {
            throw GltfError(indexed("images", i) + " is a " + imageTypeName(mime) +
                            " image, which shadelab does not decode (PNG and JPEG only); convert "
                            "it to PNG or JPEG");
        }
        out.skippedImages.insert(static_cast<int>(i));
        image = json{{"uri", "data:image/png;base64,AAAA"}}; // dropped (copyBufferImages)
        changed = true;
    }
    return changed;
}

void warnOfUndrawn(const json& root, Preflight& out) {
    if (const json* meshes = member(root, "meshes"); meshes && meshes->is_array()) {
        for (std::size_t m = 0; m < meshes->size(); ++m) {
            const json* primitives = member((*meshes)[m], "primitives");
            bool morphs = false;
            for (std::size_t p = 0; primitives && primitives->is_array() && p < primitives->size();
                 ++p) {
                const json* targets = member((*primitives)[p], "targets");
                morphs = morphs || (targets && targets->is_array() && !targets->empty());
            }
            if (morphs) {
                out.warnings.push_back(indexed("meshes", m) +
                                       " has morph targets, which shadelab does not draw: it is "
                                       "drawn in its base shape, without the default weights");
            }
        }
    }
    const json* materials = member(root, "materials");
    for (std::size_t m = 0; materials && materials->is_array() && m < materials->size(); ++m) {
        const json& material = (*materials)[m];
        const json* ext = member(material, "extensions");
        if (ext != nullptr && member(*ext, "KHR_materials_clearcoat") != nullptr) {
            out.warnings.push_back(indexed("materials", m) +
                                   ": KHR_materials_clearcoat is not drawn; the surface is drawn "
                                   "without its clear coat");
        }
        // A texture transform sits in any textureInfo of the material.
        const std::string text = material.dump();
        if (text.find("\"KHR_texture_transform\"") != std::string::npos) {
            out.warnings.push_back(indexed("materials", m) +
                                   ": KHR_texture_transform is not drawn; its textures are "
                                   "drawn untransformed (offset 0, rotation 0, scale 1)");
        }
    }
}

} // namespace

Preflight preflight(const std::vector<std::uint8_t>& bytes, bool binary) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (binary) {
        std::uint32_t length = 0;
        if (bytes.size() < 20) {
            return {};
        }
        std::memcpy(&length, bytes.data() + 12, sizeof length);
        text = text.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
    }
    json root = json::parse(text, nullptr, false);
    if (root.is_discarded() || !root.is_object()) {
        return {};
    }
    Preflight out;
    checkRequired(root);
    const bool buffers = fixBuffers(root, binary);
    const bool images = checkImages(root, out);
    warnOfUndrawn(root, out);
    if ((buffers || images) && !binary) {
        out.rewrittenJson = root.dump();
    }
    return out;
}

} // namespace shadelab::geometry::gltf
