// SPDX-License-Identifier: MIT
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "geometry/Meshes.h"
#include "geometry/ObjModel.h"
#include "geometry/ObjText.h"
#include "geometry/PolygonTriangulation.h"
#include "geometry/RegularFile.h"
#include "geometry/SmoothNormals.h"

namespace shadelab::geometry {
namespace {

// OBJ indices are counted from 1 in the file; tinyobjloader gives them from 0, and -1 for
// "none" (a relative index may resolve below that). A file may name an index it never defines.
bool defined(int index, std::size_t count) {
    return index >= 0 && static_cast<std::size_t>(index) < count;
}

// A face that lost something the file gave it: how many, and the first one's line.
struct Dropped {
    std::size_t count = 0;
    std::size_t firstLine = 0;
    void add(std::size_t line) {
        if (count++ == 0) {
            firstLine = line;
        }
    }
    // `one` and `many` say what happened: "face uses ..." and "faces use ...".
    void report(std::vector<std::string>* warnings, const std::string& one, const std::string& many,
                const std::string& outcome) const {
        if (warnings != nullptr && count > 0) {
            warnings->push_back(std::to_string(count) + " " + (count == 1 ? one : many) +
                                ", the first at line " + std::to_string(firstLine) + "; " +
                                (count == 1 ? "it gets " : "they get ") + outcome);
        }
    }
};

// Marks, for each `vn` or `vt`, whether sanitizeObj found it bad.
std::vector<std::uint8_t> flags(std::size_t count, const std::vector<std::uint32_t>& bad) {
    std::vector<std::uint8_t> out(count, 0);
    for (const std::uint32_t i : bad) {
        if (i < count) {
            out[i] = 1;
        }
    }
    return out;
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

// The whole model as one mesh; with `triangleParts`, also each triangle's part (ObjText.h).
MeshData buildMesh(const ObjText& obj, const ObjOptions& options,
                   std::vector<std::string>* warnings, std::vector<std::uint32_t>* triangleParts) {
    tinyobj::ObjReaderConfig config;
    // Polygons are ear-clipped here (PolygonTriangulation.h): tinyobjloader's own method
    // draws concave polygons wrongly.
    config.triangulate = false;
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
    const std::vector<std::uint8_t> badNormal = flags(normalCount, obj.badNormals);
    const std::vector<std::uint8_t> badUv = flags(uvCount, obj.badUvs);
    // Every face's corners in file order. tinyobjloader's own per-face counts are bytes, so
    // the counts sanitizeObj took are used.
    const std::vector<tinyobj::shape_t>& shapes = reader.GetShapes();
    std::vector<tinyobj::index_t> joined; // only where the parser made several shapes
    for (std::size_t i = 0; shapes.size() > 1 && i < shapes.size(); ++i) {
        joined.insert(joined.end(), shapes[i].mesh.indices.begin(), shapes[i].mesh.indices.end());
    }
    const std::vector<tinyobj::index_t>& ids = shapes.size() == 1 ? shapes[0].mesh.indices : joined;
    std::size_t cornerCount = 0;
    for (const std::uint32_t n : obj.faceSizes) {
        cornerCount += n;
    }
    if (cornerCount != ids.size() || obj.faceLines.size() != obj.faceSizes.size() ||
        obj.faceParts.size() != obj.faceSizes.size()) {
        throw std::runtime_error("the parser read " + std::to_string(ids.size()) +
                                 " face corners where the file has " + std::to_string(cornerCount));
    }
    MeshData mesh;
    bool hasUvs = uvCount > 0;
    // OBJ indexes position, normal and uv separately; one GPU vertex per distinct triple.
    std::unordered_map<std::tuple<int, int, int>, std::uint32_t, TripleHash> seen;
    mesh.vertices.reserve(3 * obj.triangles);
    mesh.indices.reserve(3 * obj.triangles);
    // Flat and smooth normals start from the face normals alone: the file's `vn` are unused.
    const bool fileNormals = options.normals == ObjNormals::File;
    Dropped droppedNormals, droppedUvs, crossing;
    std::vector<glm::vec3> p;
    std::size_t first = 0;
    std::size_t workLeft = maxTriangulationWorkPerFile;
    for (std::size_t face = 0; face < obj.faceSizes.size(); ++face) {
        const std::size_t n = obj.faceSizes[face];
        const std::size_t line = obj.faceLines[face];
        const tinyobj::index_t* corner = ids.data() + first;
        first += n;
        // One bad `vn` or `vt` costs the whole face its normals or uvs, as the other loaders do.
        bool normalsUsable = fileNormals, uvsUsable = true;
        p.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const tinyobj::index_t& id = corner[k];
            if (!defined(id.vertex_index, positionCount)) {
                throw std::runtime_error("line " + std::to_string(line) +
                                         ": the face uses vertex " +
                                         std::to_string(id.vertex_index + 1) +
                                         ", but the file defines " + std::to_string(positionCount));
            }
            p[k] = at3(attrib.vertices, id.vertex_index);
            if (id.normal_index != -1 && (!defined(id.normal_index, normalCount) ||
                                          badNormal[static_cast<std::size_t>(id.normal_index)])) {
                normalsUsable = false;
            }
            if (id.texcoord_index != -1 && (!defined(id.texcoord_index, uvCount) ||
                                            badUv[static_cast<std::size_t>(id.texcoord_index)])) {
                uvsUsable = false;
            }
        }
        if (fileNormals && !normalsUsable) {
            droppedNormals.add(line);
        }
        if (!uvsUsable) {
            droppedUvs.add(line);
        }
        // Most faces are triangles: they skip the triangulator and its allocations.
        static constexpr std::uint32_t triangle[3] = {0, 1, 2};
        PolygonTriangles polygon;
        if (n > 3) {
            polygon = triangulatePolygon(std::span<const glm::vec3>(p.data(), n), workLeft);
            if (!polygon.exact) {
                crossing.add(line);
            }
        }
        const std::size_t cornersOut = n > 3 ? polygon.corners.size() : 3;
        for (std::size_t t = 0; t < cornersOut; t += 3) {
            const std::uint32_t* tri = (n > 3 ? polygon.corners.data() : triangle) + t;
            const glm::vec3 cross = glm::cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]);
            if (glm::length(cross) == 0.0f) {
                continue; // a triangle without area covers no pixel and has no normal
            }
            const glm::vec3 faceNormal = glm::normalize(cross);
            if (triangleParts != nullptr) {
                triangleParts->push_back(obj.faceParts[face]);
            }
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& id = corner[tri[k]];
                // A face without normals gets its own vertices so its face normal stays flat;
                // those are never shared, so only vertices with a normal are looked up.
                const bool shared = normalsUsable && id.normal_index >= 0;
                // -2: the face's uvs were dropped, so its corners are (0, 0).
                const auto key = std::make_tuple(id.vertex_index, id.normal_index,
                                                 uvsUsable ? id.texcoord_index : -2);
                const auto found = shared ? seen.find(key) : seen.end();
                if (found != seen.end()) {
                    mesh.indices.push_back(found->second);
                    continue;
                }
                Vertex v;
                v.position = p[tri[k]];
                const glm::vec3 fileNormal =
                    shared ? at3(attrib.normals, id.normal_index) : faceNormal;
                // A zero normal in the file cannot be normalised; the face's own serves.
                v.normal = glm::length(fileNormal) > 0.0f ? glm::normalize(fileNormal) : faceNormal;
                if (!uvsUsable) {
                    v.uv = {0.0f, 0.0f};
                } else if (id.texcoord_index >= 0) {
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
    const std::string normal = " a normal (vn) that the file does not define or that is not "
                               "three finite numbers";
    droppedNormals.report(warnings, "face uses" + normal, "faces use" + normal, "face normals");
    const std::string uv = " a texture coordinate (vt) that the file does not define or that "
                           "is not finite numbers";
    droppedUvs.report(warnings, "face uses" + uv, "faces use" + uv, "uv (0, 0)");
    const std::string crossingText = " that crosses itself (or too intricate to clip)";
    crossing.report(warnings, "face is a polygon" + crossingText,
                    "faces are polygons that cross themselves (or too intricate to clip)",
                    "triangles that may overlap");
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

} // namespace

MeshData loadObj(const std::filesystem::path& file, const ObjOptions& options) {
    return loadObj(sanitizeObj(readRegularFile(file, maxObjFileBytes)), options);
}

MeshData loadObj(const ObjText& obj, const ObjOptions& options,
                 std::vector<std::string>* warnings) {
    return buildMesh(obj, options, warnings, nullptr);
}

std::vector<ObjPart> loadObjParts(const ObjText& obj, const ObjOptions& options,
                                  std::vector<std::string>* warnings) {
    std::vector<std::uint32_t> triangleParts;
    triangleParts.reserve(obj.triangles);
    MeshData whole = buildMesh(obj, options, warnings, &triangleParts);
    return splitParts(std::move(whole), triangleParts, obj.parts);
}

} // namespace shadelab::geometry
