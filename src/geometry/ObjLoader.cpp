#include <cstdint>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"
#include "geometry/SmoothNormals.h"

namespace shadelab::geometry {
namespace {

// OBJ indices are counted from 1 in the file; tinyobjloader gives them from 0, and -1 for
// "none". A file may name an index it never defines, so every one is checked before use.
void checkIndex(int index, std::size_t count, const char* what, std::size_t face, bool optional) {
    if ((optional && index == -1) || (index >= 0 && static_cast<std::size_t>(index) < count)) {
        return;
    }
    throw std::runtime_error("face " + std::to_string(face + 1) + " uses " + what + " " +
                             std::to_string(index + 1) + ", but the file defines " +
                             std::to_string(count));
}

// A hash for the (position, normal, uv) index triples: a hash table keeps the cost per vertex
// constant, where an ordered map's cache misses made a large file take many seconds.
struct TripleHash {
    std::size_t operator()(const std::tuple<int, int, int>& key) const {
        const auto [a, b, c] = key;
        // splitmix64's finaliser over the packed indices: every input bit reaches every bucket bit.
        std::uint64_t h = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) ^
                          static_cast<std::uint32_t>(b) ^
                          (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c)) << 17);
        h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
        h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
        return static_cast<std::size_t>(h ^ (h >> 31));
    }
};

glm::vec3 at3(const std::vector<tinyobj::real_t>& values, int index) {
    const auto i = static_cast<std::size_t>(index) * 3;
    return {values[i], values[i + 1], values[i + 2]};
}

} // namespace

MeshData loadObj(const std::filesystem::path& file, const ObjOptions& options) {
    return loadObj(sanitizeObj(readRegularFile(file, maxObjFileBytes)), options);
}

MeshData loadObj(const ObjText& obj, const ObjOptions& options) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    config.mtl_search_path = "";
    tinyobj::ObjReader reader;
    // From memory, with an empty material text: tinyobjloader opens no file at all (and the
    // text has no mtllib left to name one, see ObjText.h).
    if (!reader.ParseFromString(obj.text, std::string(), config)) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) {
            why.pop_back();
        }
        throw std::runtime_error(why.empty() ? "unreadable file" : why);
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    const std::size_t positionCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;
    const std::size_t uvCount = attrib.texcoords.size() / 2;
    MeshData mesh;
    bool hasUvs = uvCount > 0;
    // OBJ indexes position, normal and uv separately; one GPU vertex per distinct triple.
    std::unordered_map<std::tuple<int, int, int>, std::uint32_t, TripleHash> seen;
    std::size_t indexCount = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        indexCount += shape.mesh.indices.size();
    }
    mesh.vertices.reserve(indexCount);
    mesh.indices.reserve(indexCount);
    // Flat and smooth normals start from the face normals alone: the file's `vn` are unused.
    const bool fileNormals = options.normals == ObjNormals::File;
    std::size_t face = 0;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& ids = shape.mesh.indices;
        for (std::size_t i = 0; i + 2 < ids.size(); i += 3, ++face) {
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& id = ids[i + k];
                checkIndex(id.vertex_index, positionCount, "vertex", face, false);
                checkIndex(id.normal_index, normalCount, "normal", face, true);
                checkIndex(id.texcoord_index, uvCount, "texture coordinate", face, true);
                p[k] = at3(attrib.vertices, id.vertex_index);
            }
            const glm::vec3 cross = glm::cross(p[1] - p[0], p[2] - p[0]);
            if (glm::length(cross) == 0.0f) {
                continue; // a face without area covers no pixel and has no normal
            }
            const glm::vec3 faceNormal = glm::normalize(cross);
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& id = ids[i + k];
                // A face without normals gets its own vertices so its face normal stays flat;
                // those are never shared, so only vertices with a normal are looked up.
                const bool shared = fileNormals && id.normal_index >= 0;
                const auto key =
                    std::make_tuple(id.vertex_index, id.normal_index, id.texcoord_index);
                const auto found = shared ? seen.find(key) : seen.end();
                if (found != seen.end()) {
                    mesh.indices.push_back(found->second);
                    continue;
                }
                Vertex v;
                v.position = p[k];
                const glm::vec3 n = shared ? at3(attrib.normals, id.normal_index) : faceNormal;
                // A zero normal in the file cannot be normalised; the face's own serves.
                v.normal = glm::length(n) > 0.0f ? glm::normalize(n) : faceNormal;
                if (id.texcoord_index >= 0) {
                    const auto ti = static_cast<std::size_t>(id.texcoord_index) * 2;
                    v.uv = {attrib.texcoords[ti], attrib.texcoords[ti + 1]};
                } else {
                    hasUvs = false;
                }
                const auto index = static_cast<std::uint32_t>(mesh.vertices.size());
                if (shared) {
                    seen.emplace(key, index);
                }
                mesh.vertices.push_back(v);
                mesh.indices.push_back(index);
            }
        }
    }
    if (mesh.indices.empty()) {
        throw std::runtime_error("the OBJ file has no triangles with area");
    }
    if (options.normals == ObjNormals::Smooth) {
        smoothNormals(mesh, options.creaseDegrees);
    }
    if (hasUvs) {
        computeTangentsFromUvs(mesh);
    } else {
        for (Vertex& v : mesh.vertices) {
            v.tangent = fallbackTangent(v.normal);
        }
    }
    return mesh;
}

} // namespace shadelab::geometry
