// SPDX-License-Identifier: MIT
// Loading a glTF 2.0 model through tinygltf (see GltfModel.h). tinygltf never touches the file
// system here: every one of its file callbacks is ours, and ours reads only through
// GltfSources::read (the caller's readFileInside). Its image decoder (stb_image, which this
// project keeps off untrusted input) is replaced by a callback that keeps the bytes.

#include "geometry/GltfModel.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <limits>
#include <set>
#include <string_view>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry/GltfAccessors.h"
#include "geometry/GltfNodes.h"
#include "geometry/GltfPreflight.h"
#include "geometry/RegularFile.h"

namespace shadelab::geometry {
namespace {

// What the callbacks share during one load.
struct Loading {
    const GltfSources* sources = nullptr;
    std::uint64_t bytesRead = 0;
    std::vector<std::vector<std::uint8_t>> images; // by image index, from uris and data: URIs
    std::string refusal;                           // the first file read refused, in words
};

// Every file is "there": whether it can be read, and why not, is ReadWholeFile's answer, so
// the message says the true reason (a link, a device, outside the folder).
bool fileExists(const std::string&, void*) {
    return true;
}

// The default calls wordexp, which would expand `$(...)` and `~` in a file's uri.
std::string expandFilePath(const std::string& path, void*) {
    return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    auto& loading = *static_cast<Loading*>(user);
    const GltfLimits& limits = loading.sources->limits;
    try {
        const std::uint64_t left =
            limits.totalBytes > loading.bytesRead ? limits.totalBytes - loading.bytesRead : 0;
        const std::size_t cap =
            static_cast<std::size_t>(std::min<std::uint64_t>(limits.fileBytes, left));
        *out = loading.sources->read(path, cap);
        loading.bytesRead += out->size();
        return true;
    } catch (const FileReadError& error) {
        std::string why = error.what();
        if (error.reason() == FileReadError::Reason::TooLarge &&
            loading.bytesRead + limits.fileBytes > limits.totalBytes) {
            why = "does not fit: the model's files together may hold " +
                  std::to_string(limits.totalBytes) + " bytes (four times SHADELAB_MAX_OBJ_BYTES)";
        }
        if (error.reason() != FileReadError::Reason::NotFound && loading.refusal.empty()) {
            loading.refusal = "the file \"" + path + "\" that it names " + why;
        }
        if (err != nullptr) {
            *err += why;
        }
        return false;
    }
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    if (err != nullptr) {
        *err += "shadelab never writes a model's files";
    }
    return false;
}

// Keeps the encoded bytes; the scene layer decodes them (io/ImageDecode: libpng, libjpeg).
// An image inside a buffer view is copied later, once its range is checked: tinygltf 2.7
// hands it over without checking the view against its buffer.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
    auto& loading = *static_cast<Loading*>(user);
    if (index < 0) {
        return false;
    }
    if (loading.images.size() <= static_cast<std::size_t>(index)) {
        loading.images.resize(static_cast<std::size_t>(index) + 1);
    }
    if (image->bufferView < 0 && size > 0) {
        loading.images[static_cast<std::size_t>(index)].assign(bytes, bytes + size);
    }
    return true;
}

std::string firstLine(const std::string& text) {
    const std::string line = text.substr(0, text.find('\n'));
    return line.size() > 200 ? line.substr(0, 200) + "..." : line;
}

void copyBufferImages(const tinygltf::Model& in, Loading& loading, const std::set<int>& skipped,
                      GltfModel& out) {
    loading.images.resize(in.images.size());
    for (std::size_t i = 0; i < in.images.size(); ++i) {
        const tinygltf::Image& image = in.images[i];
        GltfImage kept;
        kept.name = image.uri.empty() || image.uri.starts_with("data:")
                        ? "image " + std::to_string(i)
                        : image.uri;
        if (image.bufferView >= 0) {
            const std::string where = "images[" + std::to_string(i) + "]";
            if (static_cast<std::size_t>(image.bufferView) >= in.bufferViews.size()) {
                throw GltfError(where + ": its bufferView does not exist; fix the index");
            }
            const tinygltf::BufferView& view =
                in.bufferViews[static_cast<std::size_t>(image.bufferView)];
            const std::uint64_t end = static_cast<std::uint64_t>(view.byteOffset) + view.byteLength;
            if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= in.buffers.size() ||
                end > in.buffers[static_cast<std::size_t>(view.buffer)].data.size()) {
                throw GltfError(where + ": its bufferView lies outside its buffer; fix the "
                                        "bufferView's byteOffset and byteLength");
            }
            const auto& data = in.buffers[static_cast<std::size_t>(view.buffer)].data;
            kept.bytes.assign(data.begin() + static_cast<std::ptrdiff_t>(view.byteOffset),
                              data.begin() + static_cast<std::ptrdiff_t>(end));
        } else {
            kept.bytes = std::move(loading.images[i]);
            if (skipped.count(static_cast<int>(i)) != 0) {
                kept.bytes.clear(); // a type not decoded, which no texture draws from
            }
            if (kept.bytes.empty() && skipped.count(static_cast<int>(i)) == 0) {
                out.warnings.push_back("the image \"" + kept.name +
                                       "\" is not in the model's folder; what uses it is drawn "
                                       "without it");
            }
        }
        out.images.push_back(std::move(kept));
    }
}

} // namespace

namespace {
std::string lowerExtension(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    for (char& c : extension) {
        c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
    return extension;
}
} // namespace

bool isGltfFile(const std::filesystem::path& file) {
    const std::string extension = lowerExtension(file);
    return extension == ".gltf" || extension == ".glb";
}

bool isBinaryGltf(const std::filesystem::path& file) {
    return lowerExtension(file) == ".glb";
}

std::size_t largestDataUri(const std::vector<std::uint8_t>& bytes, bool binary) {
    std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (binary) {
        // A .glb: a 12-byte header, then the JSON chunk's length, its type and the JSON.
        std::uint32_t length = 0;
        if (bytes.size() < 20) {
            return 0;
        }
        std::memcpy(&length, bytes.data() + 12, sizeof length);
        text = text.substr(20, std::min<std::size_t>(length, bytes.size() - 20));
    }
    std::size_t largest = 0;
    for (std::size_t at = text.find("\"data:"); at != std::string_view::npos;
         at = text.find("\"data:", at + 1)) {
        const std::size_t end = text.find('"', at + 1);
        largest = std::max(largest, (end == std::string_view::npos ? text.size() : end) - at - 1);
    }
    return largest;
}

GltfModel loadGltf(const std::vector<std::uint8_t>& bytes, bool binary,
                   const GltfSources& sources) {
    // tinygltf decodes a data: URI without asking, so its size is checked on the text first.
    const std::size_t dataUri = largestDataUri(bytes, binary);
    if (dataUri > sources.limits.dataUriBytes) {
        throw GltfError("a data: URI of " + std::to_string(dataUri) +
                        " bytes is larger than the limit of " +
                        std::to_string(sources.limits.dataUriBytes) +
                        " (a quarter of the file-size budget); move the data into a .bin file "
                        "or a .glb, or raise SHADELAB_MAX_OBJ_BYTES");
    }
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
        throw GltfError("the file is larger than tinygltf can read (4 GiB)");
    }
    // Before tinygltf, which would refuse some valid files and name the wrong cause for others.
    const gltf::Preflight preflight = gltf::preflight(bytes, binary);
    const std::vector<std::uint8_t> rewritten(preflight.rewrittenJson.begin(),
                                              preflight.rewrittenJson.end());
    const std::vector<std::uint8_t>& parsed = rewritten.empty() ? bytes : rewritten;
    Loading loading;
    loading.sources = &sources;
    tinygltf::TinyGLTF reader;
    reader.SetFsCallbacks(
        {&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &loading});
    reader.SetImageLoader(&keepImageBytes, &loading);
    reader.SetStoreOriginalJSONForExtrasAndExtensions(false);
    tinygltf::Model in;
    std::string err, warn;
    bool ok = false;
    try {
        const auto size = static_cast<unsigned int>(parsed.size());
        ok = binary ? reader.LoadBinaryFromMemory(&in, &err, &warn, parsed.data(), size, "")
                    : reader.LoadASCIIFromString(
                          &in, &err, &warn, reinterpret_cast<const char*>(parsed.data()), size, "");
    } catch (const std::exception& ex) {
        err = ex.what();
    }
    if (!loading.refusal.empty()) {
        throw GltfError(loading.refusal);
    }
    if (!ok) {
        throw GltfError("tinygltf: " + firstLine(err.empty() ? "cannot parse it" : err) +
                        "; check that it is a valid glTF 2.0 " + (binary ? ".glb" : ".gltf") +
                        " file");
    }
    GltfModel out;
    out.warnings = preflight.warnings;
    copyBufferImages(in, loading, preflight.skippedImages, out);
    gltf::readMaterials(in, out);
    gltf::readNodes(in, out); // checks the tree: every index, no node with two parents
    gltf::readMeshes(in, sources, out);
    gltf::readLightsAndCameras(in, out);
    return out;
}

} // namespace shadelab::geometry
