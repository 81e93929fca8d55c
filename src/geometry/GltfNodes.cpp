// SPDX-License-Identifier: MIT
// A parsed glTF model's materials, nodes, meshes, lights and cameras (see GltfNodes.h).

#include "geometry/GltfNodes.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "geometry/GltfAccessors.h"

namespace shadelab::geometry::gltf {
namespace {

std::string indexed(const char* list, std::size_t i) {
    return std::string(list) + "[" + std::to_string(i) + "]";
}

bool allFinite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

float finiteOr(double value, float fallback) {
    return std::isfinite(value) ? static_cast<float>(value) : fallback;
}

// A texture slot: its image and its sampler's numbers, each index checked.
template <typename Info>
GltfTextureRef textureOf(const tinygltf::Model& in, const Info& info, float scale,
                         const std::string& where, std::vector<std::string>& warnings) {
    GltfTextureRef ref;
    if (info.index < 0) {
        return ref;
    }
    if (static_cast<std::size_t>(info.index) >= in.textures.size()) {
        throw GltfError(where + ": texture " + std::to_string(info.index) +
                        " does not exist; fix the index");
    }
    const tinygltf::Texture& texture = in.textures[static_cast<std::size_t>(info.index)];
    if (texture.source < 0) {
        // glTF allows it: the image is an extension's (KTX2, WebP), none of which is read.
        warnings.push_back(where + ": texture " + std::to_string(info.index) +
                           " has no image source that shadelab reads; drawn without it");
        return ref;
    }
    if (static_cast<std::size_t>(texture.source) >= in.images.size()) {
        throw GltfError(where + ": texture " + std::to_string(info.index) +
                        " has no image (source " + std::to_string(texture.source) +
                        "); fix its source");
    }
    ref.image = texture.source;
    ref.texCoord = info.texCoord;
    ref.scale = finiteOr(scale, 1.0f);
    if (texture.sampler >= 0) {
        if (static_cast<std::size_t>(texture.sampler) >= in.samplers.size()) {
            throw GltfError(where + ": sampler " + std::to_string(texture.sampler) +
                            " does not exist; fix the index");
        }
        const tinygltf::Sampler& s = in.samplers[static_cast<std::size_t>(texture.sampler)];
        ref.magFilter = s.magFilter;
        ref.minFilter = s.minFilter;
        ref.wrapS = s.wrapS;
        ref.wrapT = s.wrapT;
    }
    return ref;
}

glm::mat4 matrixOf(const tinygltf::Node& node, const std::string& where) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16 || !allFinite(node.matrix)) {
            throw GltfError(where + ": matrix must be 16 finite numbers; fix the node");
        }
        glm::dmat4 m = glm::make_mat4(node.matrix.data()); // both column-major
        return glm::mat4(m);
    }
    glm::mat4 m(1.0f);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3 || !allFinite(node.translation)) {
            throw GltfError(where + ": translation must be 3 finite numbers; fix the node");
        }
        m = glm::translate(
            m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4 || !allFinite(node.rotation)) {
            throw GltfError(where + ": rotation must be a quaternion of 4 finite numbers "
                                    "(x, y, z, w); fix the node");
        }
        // glTF writes x, y, z, w; glm's constructor takes w first.
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(q);
        if (length < 1e-9) {
            throw GltfError(where + ": rotation is the zero quaternion; write [0, 0, 0, 1]");
        }
        m = m * glm::mat4_cast(glm::quat(q / length));
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3 || !allFinite(node.scale)) {
            throw GltfError(where + ": scale must be 3 finite numbers; fix the node");
        }
        m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return m;
}

int lightOf(const tinygltf::Node& node, std::size_t lights, const std::string& where) {
    const auto it = node.extensions.find("KHR_lights_punctual");
    if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) {
        return -1;
    }
    const tinygltf::Value& light = it->second.Get("light");
    const int index = light.IsNumber() ? static_cast<int>(light.GetNumberAsInt()) : -1;
    if (index < 0 || static_cast<std::size_t>(index) >= lights) {
        throw GltfError(where + ": KHR_lights_punctual light " + std::to_string(index) +
                        " does not exist; fix the index");
    }
    return index;
}

} // namespace

void readMaterials(const tinygltf::Model& in, GltfModel& out) {
    for (std::size_t i = 0; i < in.materials.size(); ++i) {
        const tinygltf::Material& m = in.materials[i];
        const std::string where = indexed("materials", i);
        const tinygltf::PbrMetallicRoughness& pbr = m.pbrMetallicRoughness;
        GltfMaterial g;
        g.name = m.name;
        if (pbr.baseColorFactor.size() == 4 && allFinite(pbr.baseColorFactor)) {
            g.baseColor = glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                    pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
        }
        g.metallic = std::clamp(finiteOr(pbr.metallicFactor, 1.0f), 0.0f, 1.0f);
        g.roughness = std::clamp(finiteOr(pbr.roughnessFactor, 1.0f), 0.0f, 1.0f);
        if (m.emissiveFactor.size() == 3 && allFinite(m.emissiveFactor)) {
            g.emissive = glm::vec3(m.emissiveFactor[0], m.emissiveFactor[1], m.emissiveFactor[2]);
        }
        g.baseColorTexture = textureOf(in, pbr.baseColorTexture, 1.0, where, out.warnings);
        g.metallicRoughnessTexture =
            textureOf(in, pbr.metallicRoughnessTexture, 1.0, where, out.warnings);
        g.normalTexture =
            textureOf(in, m.normalTexture, m.normalTexture.scale, where, out.warnings);
        g.occlusionTexture =
            textureOf(in, m.occlusionTexture, m.occlusionTexture.strength, where, out.warnings);
        g.emissiveTexture = textureOf(in, m.emissiveTexture, 1.0, where, out.warnings);
        g.alphaMode = m.alphaMode;
        g.alphaCutoff = finiteOr(m.alphaCutoff, 0.5f);
        g.doubleSided = m.doubleSided;
        out.materials.push_back(std::move(g));
    }
}

void readNodes(const tinygltf::Model& in, GltfModel& out) {
    std::vector<int> parents(in.nodes.size(), 0);
    for (std::size_t i = 0; i < in.nodes.size(); ++i) {
        const tinygltf::Node& node = in.nodes[i];
        const std::string where = indexed("nodes", i);
        GltfNode g;
        g.name = node.name;
        g.matrix = matrixOf(node, where);
        for (const int child : node.children) {
            if (child < 0 || static_cast<std::size_t>(child) >= in.nodes.size() ||
                static_cast<std::size_t>(child) == i) {
                throw GltfError(where + ": child " + std::to_string(child) +
                                " is not another node of the file; fix the index");
            }
            if (++parents[static_cast<std::size_t>(child)] > 1) {
                throw GltfError(indexed("nodes", static_cast<std::size_t>(child)) +
                                " has two parents; a glTF node tree gives each node one");
            }
            g.children.push_back(child);
        }
        if (node.mesh >= 0 && static_cast<std::size_t>(node.mesh) >= in.meshes.size()) {
            throw GltfError(where + ": mesh " + std::to_string(node.mesh) +
                            " does not exist; fix the index");
        }
        if (node.camera >= 0 && static_cast<std::size_t>(node.camera) >= in.cameras.size()) {
            throw GltfError(where + ": camera " + std::to_string(node.camera) +
                            " does not exist; fix the index");
        }
        g.mesh = node.mesh;
        g.camera = node.camera;
        g.light = lightOf(node, in.lights.size(), where);
        out.nodes.push_back(std::move(g));
    }
    if (!in.scenes.empty()) {
        const std::size_t scene =
            in.defaultScene >= 0 && static_cast<std::size_t>(in.defaultScene) < in.scenes.size()
                ? static_cast<std::size_t>(in.defaultScene)
                : 0;
        for (const int root : in.scenes[scene].nodes) {
            if (root < 0 || static_cast<std::size_t>(root) >= in.nodes.size()) {
                throw GltfError(indexed("scenes", scene) + ": node " + std::to_string(root) +
                                " does not exist (the file has " + std::to_string(in.nodes.size()) +
                                " nodes); fix the scene's nodes");
            }
            if (parents[static_cast<std::size_t>(root)]++ != 0) {
                throw GltfError(indexed("scenes", scene) + ": node " + std::to_string(root) +
                                " is listed twice, or is another node's child, and a scene lists "
                                "only root nodes; fix the scene's nodes");
            }
            out.roots.push_back(root);
        }
        return;
    }
    for (std::size_t i = 0; i < in.nodes.size(); ++i) {
        if (parents[i] == 0) {
            out.roots.push_back(static_cast<int>(i));
        }
    }
}

void readMeshes(const tinygltf::Model& in, const GltfSources& sources, GltfModel& out) {
    // Every node reachable from the roots once (readNodes made it a forest).
    // Breadth first, so each node's depth is known: the scene layer walks the tree
    // recursively, so its depth is bounded as a scene file's nesting is.
    std::vector<int> reached(out.roots.begin(), out.roots.end());
    std::vector<int> depth(reached.size(), 1);
    for (std::size_t k = 0; k < reached.size(); ++k) {
        const GltfNode& node = out.nodes[static_cast<std::size_t>(reached[k])];
        if (depth[k] > maxGltfDepth) {
            throw GltfError(indexed("nodes", static_cast<std::size_t>(reached[k])) +
                            " lies more than " + std::to_string(maxGltfDepth) +
                            " levels deep in the node tree; flatten the hierarchy");
        }
        reached.insert(reached.end(), node.children.begin(), node.children.end());
        depth.insert(depth.end(), node.children.size(), depth[k] + 1);
    }
    std::vector<std::uint64_t> cost(in.meshes.size(), 0);
    std::vector<bool> used(in.meshes.size(), false);
    std::uint64_t drawn = 0;
    for (const int n : reached) {
        const int mesh = out.nodes[static_cast<std::size_t>(n)].mesh;
        if (mesh < 0) {
            continue;
        }
        const auto m = static_cast<std::size_t>(mesh);
        if (!used[m]) {
            used[m] = true;
            for (std::size_t p = 0; p < in.meshes[m].primitives.size(); ++p) {
                cost[m] +=
                    primitiveCost(in, in.meshes[m].primitives[p],
                                  indexed("meshes", m) + ".primitives[" + std::to_string(p) + "]");
            }
        }
        drawn += cost[m];
    }
    if (sources.charge) {
        sources.charge(GltfCharge::Triangles, drawn);
        sources.charge(GltfCharge::Objects, reached.size());
    }
    out.meshes.resize(in.meshes.size());
    for (std::size_t m = 0; m < in.meshes.size(); ++m) {
        out.meshes[m].name = in.meshes[m].name;
        if (!used[m]) {
            continue;
        }
        for (std::size_t p = 0; p < in.meshes[m].primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = in.meshes[m].primitives[p];
            const std::string where =
                indexed("meshes", m) + ".primitives[" + std::to_string(p) + "]";
            if (primitiveCost(in, primitive, where) == 0) {
                out.warnings.push_back(where + " draws points or lines, which shadelab leaves out");
                continue;
            }
            if (primitive.material >= 0 &&
                static_cast<std::size_t>(primitive.material) >= out.materials.size()) {
                throw GltfError(where + ": material " + std::to_string(primitive.material) +
                                " does not exist; fix the index");
            }
            GltfPrimitive g{readPrimitive(in, primitive, where), primitive.material};
            if (g.mesh.indices.empty()) {
                out.warnings.push_back(where + " has no whole triangle; it is left out");
                continue;
            }
            out.meshes[m].primitives.push_back(std::move(g));
        }
    }
}

void readLightsAndCameras(const tinygltf::Model& in, GltfModel& out) {
    for (std::size_t i = 0; i < in.lights.size(); ++i) {
        const tinygltf::Light& l = in.lights[i];
        GltfLight g;
        g.name = l.name;
        if (l.type == "directional") {
            g.type = GltfLightType::Directional;
        } else if (l.type == "spot") {
            g.type = GltfLightType::Spot;
        } else if (l.type != "point") {
            // A later revision's type: an error only where a node carries it (GltfParts).
            g.type = GltfLightType::Unknown;
            g.typeName = l.type.substr(0, 64);
        }
        if (l.color.size() == 3 && allFinite(l.color)) {
            g.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
        }
        g.intensity = std::max(finiteOr(l.intensity, 1.0f), 0.0f);
        g.range = std::max(finiteOr(l.range, 0.0f), 0.0f);
        g.innerConeRadians = finiteOr(l.spot.innerConeAngle, 0.0f);
        g.outerConeRadians = finiteOr(l.spot.outerConeAngle, 0.7853982f);
        out.lights.push_back(std::move(g));
    }
    for (const tinygltf::Camera& c : in.cameras) {
        GltfCamera g;
        g.name = c.name;
        g.perspective = c.type != "orthographic";
        if (g.perspective) {
            g.yfovRadians = finiteOr(c.perspective.yfov, 0.8f);
            g.znear = finiteOr(c.perspective.znear, 0.1f);
            g.zfar = finiteOr(c.perspective.zfar, 0.0f);
        }
        out.cameras.push_back(std::move(g));
    }
}

} // namespace shadelab::geometry::gltf
