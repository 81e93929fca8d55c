// SPDX-License-Identifier: MIT
#pragma once
// The one GPU copy of every mesh: the picture, the shadow maps, the pick pass and the overlay
// all draw from it, so a mesh is uploaded once however many passes draw it. An entry is keyed
// by the mesh's address and remembers the mesh weakly, so a freed mesh whose address is reused
// is never mistaken for the old one.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geometry/MeshData.h"
#include "lighting/Material.h"
#include "render/GpuMesh.h"
#include "render/ViewFrustum.h"

namespace shadelab::render {

class MeshCache {
public:
    MeshCache() = default; // draws need a current GL context; making the cache does not
    MeshCache(const MeshCache&) = delete;
    MeshCache& operator=(const MeshCache&) = delete;

    // The mesh as `shading` draws it: the shared copy, or the faced one (render/FacedMesh.h)
    // where flat shading has no geometry stage.
    const GpuMesh& of(const std::shared_ptr<const geometry::MeshData>& mesh,
                      lighting::Shading shading = lighting::Shading::Phong,
                      VertexLayout layout = VertexLayout::Correct);
    // The mesh's bounding sphere in object space.
    const BoundingSphere& bounds(const std::shared_ptr<const geometry::MeshData>& mesh);
    // The coarser tessellations of a procedural mesh labelled `label` (render/LodMeshes.h),
    // built the first time they are asked for, so a render at full detail never pays for them.
    const std::vector<std::shared_ptr<const geometry::MeshData>>&
    coarserLevels(const std::shared_ptr<const geometry::MeshData>& mesh, const std::string& label);
    // Each level's measured distance from full detail over the bounding radius, 0 for level 0
    // (render/Lod.h), measured with the levels, once.
    const std::vector<float>& levelErrors(const std::shared_ptr<const geometry::MeshData>& mesh,
                                          const std::string& label);

    // How many meshes are on the GPU (for the test that passes share them).
    std::size_t size() const { return entries_.size(); }

private:
    struct Entry {
        std::weak_ptr<const geometry::MeshData> source;
        std::unique_ptr<GpuMesh> gpu;
        std::unique_ptr<GpuMesh> faced;       // made when flat shading first needs it
        std::unique_ptr<GpuMesh> wrongOffset; // made when teaching mistake (c) first needs it
        BoundingSphere bounds;
        bool levelsBuilt = false;
        std::vector<std::shared_ptr<const geometry::MeshData>> levels; // coarser, from 1
        std::vector<float> relativeErrors;                             // from level 0
    };
    Entry& entry(const std::shared_ptr<const geometry::MeshData>& mesh);

    std::map<const geometry::MeshData*, Entry> entries_;
};

} // namespace shadelab::render
