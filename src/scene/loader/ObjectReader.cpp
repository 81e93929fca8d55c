// SPDX-License-Identifier: MIT
// Reading the objects of the scene file and their children (see ObjectReader.h).

#include "scene/loader/ObjectReader.h"

#include "scene/loader/JsonPaths.h"
#include "scene/loader/MaterialReader.h"
#include "scene/loader/Messages.h"
#include "scene/loader/ModelParts.h"
#include "scene/loader/TransformReader.h"

namespace shadelab::scene::loader {
namespace {

MaterialId readNamedMaterial(const Validator& check, const Node& materialNode,
                             const MaterialTable& table) {
    const std::string name = materialNode.value.get<std::string>();
    const std::optional<MaterialId> id = table.find(name);
    if (!id) {
        const std::vector<MaterialId> named = table.namedIds();
        if (named.empty()) {
            check.fail(materialNode, "unknown material " + inQuotes(name) +
                                         "; the scene defines no named materials: define it in "
                                         "\"materials\" or write the material inline");
        }
        std::vector<std::string> names;
        for (const MaterialId n : named) {
            names.push_back(table.name(n));
        }
        check.fail(materialNode, "unknown material " + inQuotes(name) + "; " +
                                     suggestion(name, names, "the named materials"));
    }
    return *id;
}

// The mesh and material of a drawn object; a group (children, no mesh) has neither. An OBJ
// model of several parts becomes a group of its parts, which are returned (ModelParts.h).
std::vector<Object> readSurface(const Validator& check, Readers& readers, const Node& node,
                                MaterialTable& table, Object& object) {
    const bool hasChildren = check.has(node, "children");
    if (!check.has(node, "mesh") && hasChildren) {
        if (check.has(node, "material")) {
            check.failKey(node, "material",
                          "a group (an object with children and no \"mesh\") draws nothing, so "
                          "it has no material; add a \"mesh\" or remove \"material\"");
        }
        return {};
    }
    const Node meshNode =
        check.require(node, "mesh",
                      "add \"mesh\": \"sphere\" (or plane, cube, triangle, a parametric "
                      "or a file form), or \"children\" to make it a group");
    const MeshChoice choice = readers.meshes.read(check, meshNode, object.meshLabel);
    const ModelReaders model{readers.textures, readers.models, readers.modelLights, table,
                             readers.inlineMaterials};
    // A model drawn with its file's materials needs no "material"; one given is the base that
    // the file's values are written over.
    // A named material is the table's entry itself, so every object that names it shares it;
    // an inline one is unnamed, one entry with the inline ones written alike (InlineMaterials.h).
    MaterialId base = defaultMaterial;
    if (check.has(node, "material") || !usesFileMaterials(check, meshNode, choice, model)) {
        const Node materialNode = check.require(
            node, "material", "add \"material\": the name of a material or an inline one");
        base = materialNode.value.is_string()
                   ? readNamedMaterial(check, materialNode, table)
                   : readers.inlineMaterials.add(
                         table, readMaterial(check, materialNode, readers.textures));
    }
    return readModelParts(check, meshNode, choice, base, model, object);
}

// Names are unique in the whole scene, since attachedTo and picking refer to objects by them.
void checkUniqueName(const Validator& check, const Node& nameNode, const std::string& name,
                     const std::vector<Object>& objects) {
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (objects[i].name == name) {
            check.fail(nameNode, "the name " + inQuotes(name) + " is already object " +
                                     std::to_string(i) +
                                     "'s; names are unique in the whole scene, so rename one");
        }
    }
}

void readObject(const Validator& check, Readers& readers, const Node& node, MaterialTable& table,
                std::vector<Object>& objects, int parent) {
    check.requireObject(node, "an object with a \"mesh\" and a \"material\"");
    check.checkKeys(
        node, {"name", "description", "mesh", "material", "transform", "children", "castsShadows"},
        " in an object");
    Object object;
    object.parent = parent;
    if (check.has(node, "name")) {
        const Node nameNode = check.member(node, "name");
        object.name = check.string(nameNode);
        if (!object.name.empty()) {
            checkUniqueName(check, nameNode, object.name, objects);
        }
    }
    if (check.has(node, "description")) {
        object.description = check.string(check.member(node, "description"));
    }
    if (check.has(node, "children")) {
        const Node children = check.member(node, "children");
        check.requireArray(children, "a list of objects");
        if (children.value.empty() && !check.has(node, "mesh")) {
            check.fail(children, "a group with nothing in it draws nothing; add an object to "
                                 "\"children\" or give the object a \"mesh\"");
        }
    }
    std::vector<Object> parts = readSurface(check, readers, node, table, object);
    if (check.has(node, "transform")) {
        object.transform = readTransform(check, check.member(node, "transform"));
    }
    // Not inherited (SCENE_FORMAT.md): each object says it for itself.
    if (check.has(node, "castsShadows")) {
        if (!check.has(node, "mesh")) {
            check.failKey(node, "castsShadows",
                          "a group (an object with children and no \"mesh\") draws nothing, "
                          "so it casts nothing; \"castsShadows\" is not inherited, so put it "
                          "on each child");
        }
        object.castsShadows = check.boolean(check.member(node, "castsShadows"));
    }
    const int index = static_cast<int>(objects.size());
    readers.modelLights.resolve(index);
    for (Object& part : parts) {
        if (!part.name.empty()) {
            checkUniqueName(check, check.member(node, "name"), part.name, objects);
        }
        part.parent = part.parent < 0 ? index : index + 1 + part.parent;
        part.castsShadows = object.castsShadows;
    }
    objects.push_back(std::move(object));
    for (Object& part : parts) {
        objects.push_back(std::move(part));
    }
    if (check.has(node, "children")) {
        readObjects(check, readers, check.member(node, "children"), table, objects, index);
    }
}

} // namespace

void readObjects(const Validator& check, Readers& readers, const Node& list, MaterialTable& table,
                 std::vector<Object>& objects, int parent) {
    for (std::size_t i = 0; i < list.value.size(); ++i) {
        readObject(check, readers, check.element(list, i), table, objects, parent);
    }
}

} // namespace shadelab::scene::loader
