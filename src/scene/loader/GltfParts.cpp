// SPDX-License-Identifier: MIT
// A glTF model's node tree as the parts of an object (see GltfParts.h).

#include "scene/loader/GltfParts.h"

#include <map>

#include <glm/matrix.hpp>

#include "scene/Text.h"
#include "scene/loader/GltfLights.h"
#include "scene/loader/GltfMaterials.h"

namespace shadelab::scene::loader {
namespace {

// A node's label: its name, or "node K"; a repeat gets " #K", so every part's name is unique.
std::vector<std::string> nodeLabels(const geometry::GltfModel& model) {
    std::vector<std::string> labels;
    std::map<std::string, int> used;
    for (std::size_t i = 0; i < model.nodes.size(); ++i) {
        const std::string& name = model.nodes[i].name;
        std::string label = name.empty() ? "node " + std::to_string(i) : printableWord(name);
        const int seen = used[label]++;
        labels.push_back(seen == 0 ? label : label + " #" + std::to_string(seen + 1));
    }
    return labels;
}

struct TreeBuilder {
    const Validator& check;
    const Node& meshNode;
    ModelLights* lights; // null: the file's lights and cameras are not used
    const FileModel& model;
    const Object& object;
    const std::vector<MaterialId>& materials; // the file's, as entries; empty: `base` for all
    MaterialId base;
    std::vector<std::string> labels;
    std::vector<Object> parts;

    Object part(const std::string& label, int parent) const {
        Object p;
        p.name = object.name.empty() ? std::string() : object.name + "/" + label;
        p.meshLabel = object.meshLabel + ": " + label;
        p.parent = parent;
        p.filePart = true;
        return p;
    }

    void draw(Object& p, const geometry::GltfPrimitive& primitive,
              std::shared_ptr<const geometry::MeshData> mesh) const {
        p.mesh = std::move(mesh);
        p.material = primitive.material >= 0 && !materials.empty()
                         ? materials[static_cast<std::size_t>(primitive.material)]
                         : base;
    }

    void add(int index, int parent) {
        const geometry::GltfModel& gltf = model.gltf->model;
        const geometry::GltfNode& node = gltf.nodes[static_cast<std::size_t>(index)];
        const std::string& label = labels[static_cast<std::size_t>(index)];
        if (glm::determinant(node.matrix) == 0.0f) {
            // A scale of 0 is valid glTF and the usual way to hide a node: its whole subtree
            // draws nothing (and would have a normal matrix of infinities).
            return;
        }
        Object p = part(label, parent);
        p.transform.then<MatrixStep>(node.matrix);
        const int self = static_cast<int>(parts.size());
        parts.push_back(std::move(p));
        const bool knownLight =
            node.light >= 0 && gltf.lights[static_cast<std::size_t>(node.light)].type !=
                                   geometry::GltfLightType::Unknown;
        if (lights != nullptr && node.light >= 0 && !knownLight) {
            check.warn(
                meshNode,
                "mesh file " + model.shownName + ": nodes[" + std::to_string(index) +
                    "] carries a light of the type '" +
                    printableWord(gltf.lights[static_cast<std::size_t>(node.light)].typeName) +
                    "', which shadelab does not know; it is left out");
        }
        if (lights != nullptr && knownLight) {
            check.charge(meshNode, Resource::Lights, 1);
            lights->pending.push_back(
                {sceneLight(gltf.lights[static_cast<std::size_t>(node.light)]), self});
        }
        if (lights != nullptr && node.camera >= 0 && !lights->pendingCamera && !lights->camera) {
            lights->pendingCamera =
                ModelLights::Camera{gltf.cameras[static_cast<std::size_t>(node.camera)], self};
        }
        if (node.mesh >= 0) {
            const auto m = static_cast<std::size_t>(node.mesh);
            const auto& primitives = gltf.meshes[m].primitives;
            const auto& meshes = model.gltf->meshes[m];
            if (primitives.size() == 1) {
                draw(parts[static_cast<std::size_t>(self)], primitives[0], meshes[0]);
            }
            for (std::size_t k = 0; primitives.size() > 1 && k < primitives.size(); ++k) {
                const int material = primitives[k].material;
                std::string name = "primitive " + std::to_string(k);
                if (material >= 0 &&
                    !gltf.materials[static_cast<std::size_t>(material)].name.empty()) {
                    name += " (" +
                            printableWord(gltf.materials[static_cast<std::size_t>(material)].name) +
                            ")";
                }
                Object child = part(label + "/" + name, self);
                draw(child, primitives[k], meshes[k]);
                parts.push_back(std::move(child));
            }
        }
        for (const int child : node.children) {
            add(child, self);
        }
    }
};

} // namespace

bool usesGltfMaterials(const Validator& check, const Node& meshNode, const MeshChoice& choice) {
    if (!choice.model || !choice.model->gltf || choice.materials == MaterialSource::Scene) {
        return false;
    }
    if (choice.model->gltf->model.materials.empty()) {
        if (choice.materials == MaterialSource::File) {
            check.failKey(meshNode, "materials",
                          "the glTF file has no materials; remove \"materials\" or give the "
                          "object a \"material\"");
        }
        return false;
    }
    return true;
}

std::vector<Object> readGltfParts(const Validator& check, const Node& meshNode,
                                  const MeshChoice& choice, MaterialId base, ModelReaders readers,
                                  Object& object) {
    const FileModel& model = *choice.model;
    const Node fileNode = check.member(meshNode, "file");
    object.mesh = nullptr; // the object is the group of the model's root nodes
    object.material = base;
    // One entry per material of the file, which its primitives share.
    std::vector<MaterialId> materials;
    if (usesGltfMaterials(check, meshNode, choice)) {
        for (SurfaceMaterial& surface : readGltfMaterials(
                 check, fileNode, model, readers.table[base], readers.textures,
                 [&](const std::string& line) { readers.materials.warnOnce(line); })) {
            materials.push_back(readers.inlineMaterials.add(readers.table, std::move(surface)));
        }
    }
    TreeBuilder tree{check,
                     meshNode,
                     choice.useFileLights ? &readers.lights : nullptr,
                     model,
                     object,
                     materials,
                     base,
                     nodeLabels(model.gltf->model),
                     {}};
    for (const int root : model.gltf->model.roots) {
        tree.add(root, -1);
    }
    check.charge(meshNode, Resource::Objects, tree.parts.size());
    return std::move(tree.parts);
}

} // namespace shadelab::scene::loader
