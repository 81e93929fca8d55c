// SPDX-License-Identifier: MIT
// Reading a glTF file mesh (see MeshReader.h): its bytes through the same bounded read as an
// OBJ file, then geometry::loadGltf with every file it names opened by readModelFile (inside
// the model's folder, on disk or among the embedded files) and the budget charged before the
// meshes are built. Its objects are made by the object that uses it (GltfParts.h).

#include <algorithm>
#include <exception>

#include "geometry/GltfModel.h"
#include "geometry/RegularFile.h"
#include "scene/SceneLoader.h"
#include "scene/Text.h"
#include "scene/loader/MeshReader.h"
#include "scene/loader/Messages.h"
#include "scene/loader/ModelFiles.h"

namespace shadelab::scene::loader {
namespace {

std::uint64_t drawnTriangles(const GltfFileModel& file) {
    std::vector<int> reached(file.model.roots.begin(), file.model.roots.end());
    std::uint64_t triangles = 0;
    for (std::size_t k = 0; k < reached.size(); ++k) {
        const geometry::GltfNode& node = file.model.nodes[static_cast<std::size_t>(reached[k])];
        reached.insert(reached.end(), node.children.begin(), node.children.end());
        if (node.mesh >= 0) {
            for (const auto& mesh : file.meshes[static_cast<std::size_t>(node.mesh)]) {
                triangles += mesh->triangleCount();
            }
        }
    }
    return triangles;
}

} // namespace

MeshChoice MeshReader::readGltf(const Validator& check, const Node& node,
                                const std::filesystem::path& file, bool embedded,
                                const std::string& key, MaterialSource materials) {
    const Node fileNode = check.member(node, "file");
    for (const char* objOnly : {"normals", "creaseDegrees"}) {
        if (check.has(node, objOnly)) {
            check.failKey(node, objOnly,
                          "applies to OBJ files only; a glTF file's normals are its own (flat "
                          "where it has none), so remove it");
        }
    }
    const std::string shown = printableWord(file.string(), 256);
    const std::string text = readFileText(check, fileNode, file, embedded);
    const std::vector<std::uint8_t> bytes(text.begin(), text.end());
    const std::uint64_t budgetBytes = check.budget().objFileBytes;
    geometry::GltfSources sources;
    sources.limits.fileBytes = static_cast<std::size_t>(
        std::min<std::uint64_t>({budgetBytes, maxAssetBytes, SIZE_MAX - 1}));
    sources.limits.totalBytes = 4 * budgetBytes;
    sources.limits.dataUriBytes = static_cast<std::size_t>(budgetBytes / 4);
    const std::filesystem::path folder = file.parent_path();
    sources.read = [&](const std::string& uri, std::size_t maxBytes) {
        return readModelFile(folder, embedded, uri, maxBytes).bytes;
    };
    sources.charge = [&](geometry::GltfCharge what, std::uint64_t amount) {
        if (what == geometry::GltfCharge::Triangles) {
            check.charge(node, Resource::Triangles, amount);
        } else if (amount > check.budget().objects) {
            // Each node becomes an object (GltfParts.h), charged where it is made; a file with
            // more than the whole budget is refused before anything is built.
            check.charge(node, Resource::Objects, amount);
        }
    };
    auto gltf = std::make_shared<GltfFileModel>();
    try {
        gltf->model = geometry::loadGltf(bytes, geometry::isBinaryGltf(file), sources);
    } catch (const SceneError&) {
        throw;
    } catch (const geometry::GltfError& ex) {
        check.fail(fileNode, "mesh file " + shown + ": " + escapeControls(ex.what()));
    } catch (const std::exception& ex) {
        check.fail(fileNode, "cannot load mesh file " + shown + ": " + escapeControls(ex.what()) +
                                 "; check that it is a valid glTF 2.0 file");
    }
    for (geometry::GltfMesh& mesh : gltf->model.meshes) {
        auto& primitives = gltf->meshes.emplace_back();
        for (geometry::GltfPrimitive& primitive : mesh.primitives) {
            primitives.push_back(
                std::make_shared<const geometry::MeshData>(std::move(primitive.mesh)));
            primitive.mesh = {};
        }
    }
    gltf->drawnTriangles = drawnTriangles(*gltf);
    for (const std::string& warning : gltf->model.warnings) {
        warnings_.push_back("mesh file " + shown + ": " + escapeControls(warning));
    }
    auto model = std::make_shared<FileModel>();
    model->key = key;
    model->shownName = shown;
    model->folder = folder;
    model->embedded = embedded;
    model->gltf = std::move(gltf);
    return MeshChoice{nullptr, model, materials};
}

} // namespace shadelab::scene::loader
