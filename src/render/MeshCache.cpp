// SPDX-License-Identifier: MIT
#include "render/MeshCache.h"

#include "gl/Capabilities.h"
#include "render/Lod.h"
#include "render/LodMeshes.h"

namespace shadelab::render {

MeshCache::Entry& MeshCache::entry(const std::shared_ptr<const geometry::MeshData>& mesh) {
    Entry& cached = entries_[mesh.get()];
    if (!cached.gpu || cached.source.lock() != mesh) {
        cached = Entry{};
        cached.gpu = std::make_unique<GpuMesh>(*mesh);
        cached.source = mesh;
        cached.bounds = boundingSphere(*mesh);
    }
    return cached;
}

const GpuMesh& MeshCache::of(const std::shared_ptr<const geometry::MeshData>& mesh,
                             lighting::Shading shading, VertexLayout layout) {
    Entry& cached = entry(mesh);
    if (layout == VertexLayout::NormalOffsetThreeBytes) {
        if (!cached.wrongOffset) {
            cached.wrongOffset = std::make_unique<GpuMesh>(*mesh, layout);
        }
        return *cached.wrongOffset;
    }
    if (shading != lighting::Shading::Flat || gl::capabilities().geometryShaders) {
        return *cached.gpu;
    }
    if (!cached.faced) {
        cached.faced = std::make_unique<GpuMesh>(GpuMesh::faced(*mesh));
    }
    return *cached.faced;
}

const BoundingSphere& MeshCache::bounds(const std::shared_ptr<const geometry::MeshData>& mesh) {
    return entry(mesh).bounds;
}

const std::vector<std::shared_ptr<const geometry::MeshData>>&
MeshCache::coarserLevels(const std::shared_ptr<const geometry::MeshData>& mesh,
                         const std::string& label) {
    Entry& cached = entry(mesh);
    if (!cached.levelsBuilt) {
        cached.levels = render::coarserLevels(label);
        cached.relativeErrors = relativeLevelErrors(*mesh, cached.levels, cached.bounds.radius);
        cached.levelsBuilt = true;
    }
    return cached.levels;
}

const std::vector<float>&
MeshCache::levelErrors(const std::shared_ptr<const geometry::MeshData>& mesh,
                       const std::string& label) {
    coarserLevels(mesh, label);
    return entry(mesh).relativeErrors;
}

} // namespace shadelab::render
