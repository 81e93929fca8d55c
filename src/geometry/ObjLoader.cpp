#include <map>
#include <stdexcept>
#include <tuple>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "geometry/Meshes.h"

namespace shadelab::geometry {

MeshData loadObj(const std::filesystem::path& file) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(file.string(), config)) {
        std::string why = reader.Error();
        while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) {
            why.pop_back();
        }
        throw std::runtime_error(file.string() +
                                 ": cannot load OBJ: " + (why.empty() ? "unreadable file" : why));
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    MeshData mesh;
    bool hasUvs = !attrib.texcoords.empty();
    // OBJ indexes position, normal and uv separately; one GPU vertex per distinct triple.
    std::map<std::tuple<int, int, int>, std::uint32_t> seen;
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        const auto& ids = shape.mesh.indices;
        for (std::size_t i = 0; i + 2 < ids.size(); i += 3) {
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const int vi = ids[i + k].vertex_index;
                p[k] = {attrib.vertices[3 * vi], attrib.vertices[3 * vi + 1],
                        attrib.vertices[3 * vi + 2]};
            }
            const glm::vec3 faceNormal = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& id = ids[i + k];
                // A face without normals gets its own vertices so its face normal stays flat.
                const int normalKey =
                    id.normal_index >= 0 ? id.normal_index : -1 - static_cast<int>(i);
                const auto key = std::make_tuple(id.vertex_index, normalKey, id.texcoord_index);
                auto [it, inserted] = seen.try_emplace(key, 0);
                if (inserted) {
                    Vertex v;
                    v.position = p[k];
                    if (id.normal_index >= 0) {
                        const int ni = id.normal_index;
                        v.normal = glm::normalize(glm::vec3(attrib.normals[3 * ni],
                                                            attrib.normals[3 * ni + 1],
                                                            attrib.normals[3 * ni + 2]));
                    } else {
                        v.normal = faceNormal;
                    }
                    if (id.texcoord_index >= 0) {
                        const int ti = id.texcoord_index;
                        v.uv = {attrib.texcoords[2 * ti], attrib.texcoords[2 * ti + 1]};
                    } else {
                        hasUvs = false;
                    }
                    it->second = static_cast<std::uint32_t>(mesh.vertices.size());
                    mesh.vertices.push_back(v);
                }
                mesh.indices.push_back(it->second);
            }
        }
    }
    if (mesh.indices.empty()) {
        throw std::runtime_error(file.string() + ": the OBJ file has no triangles");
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
