// SPDX-License-Identifier: MIT
// An OBJ model's object and its parts (see ModelParts.h).

#include "scene/loader/ModelParts.h"

#include <algorithm>
#include <map>

#include "scene/Text.h"
#include "scene/loader/GltfParts.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {
namespace {

// What the UI and the part's name call each part: its o/g name where that is the model's only
// part of the name, "name (material)" where one name has several materials, the material alone
// for faces with no name, and "part K" for neither; a repeat gets " #K".
std::vector<std::string> partLabels(const std::vector<FilePart>& parts) {
    std::map<std::string, int> perName;
    for (const FilePart& part : parts) {
        ++perName[part.key.name];
    }
    std::vector<std::string> labels;
    std::map<std::string, int> used;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const geometry::ObjPartKey& key = parts[i].key;
        std::string label = key.name;
        if (label.empty()) {
            label = key.material.empty() ? "part " + std::to_string(i + 1) : key.material;
        } else if (perName[key.name] > 1 && !key.material.empty()) {
            label += " (" + key.material + ")";
        }
        const int seen = used[label]++;
        labels.push_back(seen == 0 ? label : label + " #" + std::to_string(seen + 1));
    }
    return labels;
}

} // namespace

bool usesFileMaterials(const Validator& check, const Node& meshNode, const MeshChoice& choice,
                       ModelReaders readers) {
    if (choice.model && choice.model->gltf) {
        return usesGltfMaterials(check, meshNode, choice);
    }
    if (!choice.model || choice.materials == MaterialSource::Scene) {
        return false;
    }
    const Node fileNode = check.member(meshNode, "file");
    if (choice.model->libraries.empty()) {
        if (choice.materials == MaterialSource::File) {
            check.failKey(meshNode, "materials",
                          "the model names no material library (no 'mtllib' line); remove "
                          "\"materials\" or add the library to the OBJ file");
        }
        return false;
    }
    return !readers.materials.read(check, fileNode, *choice.model, readers.textures).empty();
}

std::vector<Object> readModelParts(const Validator& check, const Node& meshNode,
                                   const MeshChoice& choice, MaterialId base, ModelReaders readers,
                                   Object& object) {
    object.material = base;
    if (!choice.model) {
        object.mesh = choice.mesh;
        return {};
    }
    if (choice.model->gltf) {
        return readGltfParts(check, meshNode, choice, base, readers, object);
    }
    const Node fileNode = check.member(meshNode, "file");
    const bool fromFile = usesFileMaterials(check, meshNode, choice, readers);
    const FileModel& model = *choice.model;
    // One entry per material of the library that the parts use, shared by those parts.
    const auto materialOf = [&](const std::string& usemtl) -> MaterialId {
        if (!fromFile) {
            return base;
        }
        const auto& library = readers.materials.read(check, fileNode, model, readers.textures);
        if (const auto it = library.find(usemtl); it != library.end()) {
            return readers.inlineMaterials.add(
                readers.table,
                readers.materials.apply(check, fileNode, it->second, readers.table[base]));
        }
        if (!usemtl.empty()) {
            readers.materials.warnOnce("mesh file " + model.shownName + ": usemtl " +
                                       inQuotes(printableWord(usemtl)) +
                                       " is in none of its material libraries; those faces get "
                                       "the object's material");
        }
        return base;
    };
    if (model.parts.size() == 1) {
        object.mesh = model.parts.front().mesh;
        object.material = materialOf(model.parts.front().key.material);
        return {};
    }
    // Several parts: the object becomes their group, and each part an object of its own.
    check.charge(meshNode, Resource::Objects, model.parts.size());
    object.mesh = nullptr;
    const std::vector<std::string> labels = partLabels(model.parts);
    std::vector<Object> parts;
    parts.reserve(model.parts.size());
    for (std::size_t i = 0; i < model.parts.size(); ++i) {
        Object part;
        part.name = object.name.empty() ? std::string() : object.name + "/" + labels[i];
        part.meshLabel = object.meshLabel + ": " + labels[i];
        part.mesh = model.parts[i].mesh;
        part.material = materialOf(model.parts[i].key.material);
        part.filePart = true;
        parts.push_back(std::move(part));
    }
    return parts;
}

} // namespace shadelab::scene::loader
