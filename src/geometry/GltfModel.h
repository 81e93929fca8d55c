// SPDX-License-Identifier: MIT
#pragma once
// A glTF 2.0 model (.gltf with its buffers and images, or .glb) as plain data: its node tree,
// one mesh per primitive, its metallic-roughness materials, the image bytes (not decoded: the
// scene layer decodes them with our own decoders), and its KHR_lights_punctual lights and
// cameras. Parsed by Debian's tinygltf, with every file access replaced by `GltfSources::read`
// (the caller's confined reader) and its image decoder replaced by one that keeps the bytes.
//
// Everything is checked before it is allocated: the file sizes by `read`'s caps, data: URIs
// against `GltfLimits::dataUriBytes` before the JSON is parsed, every accessor's range against
// its buffer, every index against the vertex count, and the triangle and object counts through
// `GltfSources::charge` before the meshes are built (docs/security.md).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "geometry/MeshData.h"

namespace shadelab::geometry {

// A texture slot of a material: the image and how it is sampled (glTF's numbers).
struct GltfTextureRef {
    int image = -1;                     // into GltfModel::images; -1: none
    int texCoord = 0;                   // TEXCOORD_n; only 0 is drawn
    float scale = 1.0f;                 // the normal map's scale, the occlusion map's strength
    int magFilter = -1, minFilter = -1; // -1: the file says nothing
    int wrapS = 10497, wrapT = 10497;   // REPEAT
    explicit operator bool() const { return image >= 0; }
};

struct GltfMaterial {
    std::string name;
    glm::vec4 baseColor{1.0f}; // linear RGBA
    float metallic = 1.0f;
    float roughness = 1.0f; // perceptual roughness r: GGX alpha = r^2 (docs/lighting.md)
    glm::vec3 emissive{0.0f};
    GltfTextureRef baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture,
        emissiveTexture;
    std::string alphaMode = "OPAQUE"; // "MASK", "BLEND": kept for the transparency keys
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
};

struct GltfImage {
    std::string name; // its uri, or "image K" for one inside a buffer or a data: URI
    std::vector<std::uint8_t> bytes;
};

struct GltfPrimitive {
    MeshData mesh;
    int material = -1; // -1: the default material (the scene's)
};

struct GltfMesh {
    std::string name;
    std::vector<GltfPrimitive> primitives; // triangles only; points and lines are left out
};

enum class GltfLightType { Directional, Point, Spot, Unknown };
struct GltfLight {
    std::string name;
    GltfLightType type = GltfLightType::Point;
    std::string typeName; // Unknown's, as the file writes it
    glm::vec3 color{1.0f};
    float intensity = 1.0f; // candela (point, spot) or lux (directional), as the file says
    float range = 0.0f;     // 0: unlimited
    float innerConeRadians = 0.0f, outerConeRadians = 0.7853982f;
};

struct GltfCamera {
    std::string name;
    bool perspective = true;
    float yfovRadians = 0.8f, znear = 0.1f, zfar = 0.0f; // zfar 0: unlimited
};

struct GltfNode {
    std::string name;
    glm::mat4 matrix{1.0f}; // its matrix, or T * R * S
    int mesh = -1, light = -1, camera = -1;
    std::vector<int> children;
};

struct GltfModel {
    std::vector<GltfNode> nodes;
    std::vector<int> roots; // the default scene's nodes (the first scene's, or every root)
    std::vector<GltfMesh> meshes;
    std::vector<GltfMaterial> materials;
    std::vector<GltfImage> images;
    std::vector<GltfLight> lights;
    std::vector<GltfCamera> cameras;
    std::vector<std::string> warnings; // what was read past, one line each
};

enum class GltfCharge { Triangles, Objects };

// The deepest node tree read: far past what exporters write (a rig is some 30 levels), and
// a bound on the recursion of whoever walks it.
inline constexpr int maxGltfDepth = 256;

// What a load may read, and how big a data: URI may be.
struct GltfLimits {
    std::size_t fileBytes = 64u * 1024u * 1024u;     // each .bin or image file
    std::uint64_t totalBytes = 256u * 1024u * 1024u; // all of them together
    std::size_t dataUriBytes = 16u * 1024u * 1024u;  // each data: URI, as written (base64)
};

struct GltfSources {
    // The bytes of `uri` (percent-decoded, relative to the model's folder), at most `maxBytes`;
    // throws FileReadError (RegularFile.h) when it is refused or missing.
    std::function<std::vector<std::uint8_t>(const std::string& uri, std::size_t maxBytes)> read;
    // Called before the meshes and the node tree are built; throws to refuse.
    std::function<void(GltfCharge what, std::uint64_t amount)> charge;
    GltfLimits limits;
};

// The error of a glTF file: what is wrong and where in the file ("meshes[0].primitives[1]"),
// with the fix; the caller adds the file's name and position.
class GltfError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `bytes` is the whole .gltf or .glb (`binary`). Throws GltfError, or FileReadError's text for
// a buffer or image that `read` refused (wrapped in a GltfError naming the uri).
GltfModel loadGltf(const std::vector<std::uint8_t>& bytes, bool binary, const GltfSources& sources);

// Whether `file` is a glTF model by its extension (.gltf or .glb, any case), and a binary one.
bool isGltfFile(const std::filesystem::path& file);
bool isBinaryGltf(const std::filesystem::path& file);

// The largest data: URI in a .gltf's text or a .glb's JSON chunk, in bytes as written.
std::size_t largestDataUri(const std::vector<std::uint8_t>& bytes, bool binary);

} // namespace shadelab::geometry
