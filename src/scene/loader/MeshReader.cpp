// Reading and sharing an object's mesh (see MeshReader.h).

#include "scene/loader/MeshReader.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <system_error>
#include <utility>
#include <vector>

#include "geometry/Meshes.h"
#include "geometry/ObjText.h"
#include "geometry/RegularFile.h"
#include "scene/SceneLoader.h"
#include "scene/Text.h"
#include "scene/loader/Messages.h"

namespace shadelab::scene::loader {

std::shared_ptr<const geometry::MeshData> MeshReader::read(const Validator& check, const Node& node,
                                                           std::string& label) {
    const std::vector<std::string> builtins{"sphere", "plane", "cube", "triangle"};
    std::string type;
    geometry::SphereDesc sphere;
    std::filesystem::path file;
    if (node.value.is_object()) {
        if (check.has(node, "file")) {
            check.checkKeys(node, {"file"}, " in a file mesh");
            const Node fileNode = check.member(node, "file");
            const std::string name = check.string(fileNode);
            if (name.empty()) {
                check.fail(fileNode, "must not be empty; give the path of an OBJ file");
            }
            file = std::filesystem::path(name);
            if (file.is_relative()) {
                file = base_ / file;
            }
            file = file.lexically_normal();
            const std::string shownFile = printableWord(file.string(), 256);
            std::error_code ec;
            const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, ec);
            const std::string key = "file:" + (ec ? file.string() : canonical.string());
            label = name;
            if (auto it = meshes_.find(key); it != meshes_.end()) {
                check.charge(node, Resource::Triangles, it->second->indices.size() / 3);
                return it->second;
            }
            // Read here, with a size cap and only if it is a regular file, so the OBJ parser
            // never opens anything itself (geometry/RegularFile.h, ObjText.h).
            std::string text;
            try {
                text = geometry::readRegularFile(file, geometry::maxObjFileBytes);
            } catch (const geometry::FileReadError& ex) {
                using Reason = geometry::FileReadError::Reason;
                if (ex.reason() == Reason::NotFound) {
                    check.fail(fileNode, "mesh file not found: " + shownFile +
                                             "; check the path, which is relative to the scene "
                                             "file's folder");
                }
                if (ex.reason() == Reason::NotRegular) {
                    check.fail(fileNode, "mesh file " + shownFile + " " + ex.what() +
                                             "; give the path of an OBJ file");
                }
                check.fail(fileNode, "cannot read mesh file " + shownFile + ": " + ex.what() +
                                         "; check the path");
            }
            try {
                const geometry::ObjText obj = geometry::sanitizeObj(text);
                text = std::string(); // the rewritten copy is all the parser needs
                check.charge(node, Resource::Triangles, obj.triangles);
                auto mesh = std::make_shared<const geometry::MeshData>(geometry::loadObj(obj));
                meshes_.emplace(key, mesh);
                return mesh;
            } catch (const SceneError&) {
                throw;
            } catch (const std::exception& ex) {
                check.fail(fileNode, "cannot load mesh file " + shownFile + ": " +
                                         escapeControls(ex.what()) +
                                         "; check that it is a valid Wavefront OBJ file");
            }
        }
    } else if (!node.value.is_string()) {
        check.wrongType(node, "a mesh: a built-in name such as \"sphere\", {\"type\": \"sphere\", "
                              "\"slices\": S, \"stacks\": T} or {\"file\": \"model.obj\"}");
    }
    const Node typeNode =
        node.value.is_string()
            ? node
            : check.require(node, "type",
                            "add \"type\": \"sphere\" (or plane, cube, triangle), or use the file "
                            "form {\"file\": \"model.obj\"}");
    type = check.string(typeNode);
    if (std::find(builtins.begin(), builtins.end(), type) == builtins.end()) {
        check.fail(typeNode, "unknown mesh " + inQuotes(type) + "; " +
                                 suggestion(type, builtins, "built-in meshes") +
                                 " (or use {\"file\": \"model.obj\"})");
    }
    if (node.value.is_object()) {
        if (type == "sphere") {
            check.checkKeys(node, {"type", "slices", "stacks"}, " in a sphere mesh");
            if (check.has(node, "slices")) {
                sphere.slices =
                    static_cast<int>(check.integer(check.member(node, "slices"), 3, 4096));
            }
            if (check.has(node, "stacks")) {
                sphere.stacks =
                    static_cast<int>(check.integer(check.member(node, "stacks"), 2, 4096));
            }
        } else {
            check.checkKeys(node, {"type"}, " (the " + type + " mesh takes no parameters)");
        }
    }
    std::string key = type;
    if (type == "sphere") {
        key = "sphere " + std::to_string(sphere.slices) + "x" + std::to_string(sphere.stacks);
    }
    label = key;
    if (auto it = meshes_.find(key); it != meshes_.end()) {
        check.charge(node, Resource::Triangles, it->second->indices.size() / 3);
        return it->second;
    }
    // Charged before it is built: the largest sphere is 33 million triangles. The small
    // fixed meshes are charged once built.
    if (type == "sphere") {
        check.charge(node, Resource::Triangles,
                     2ull * static_cast<std::uint64_t>(sphere.slices) *
                         static_cast<std::uint64_t>(sphere.stacks - 1));
    }
    geometry::MeshData data;
    if (type == "sphere") {
        data = geometry::makeSphere(sphere);
    } else if (type == "plane") {
        data = geometry::makePlane();
    } else if (type == "cube") {
        data = geometry::makeCube();
    } else {
        data = geometry::makeTriangle();
    }
    if (type != "sphere") {
        check.charge(node, Resource::Triangles, data.indices.size() / 3);
    }
    auto mesh = std::make_shared<const geometry::MeshData>(std::move(data));
    meshes_.emplace(key, mesh);
    return mesh;
}

} // namespace shadelab::scene::loader
