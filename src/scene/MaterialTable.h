// SPDX-License-Identifier: MIT
#pragma once
// The scene's materials, each once, with an identity and a version (docs/architecture.md,
// "Materials"). A named material of the file ("materials") and every material written inline
// is one entry; an object holds the id of its entry, so objects that name one material share
// it, an edit of it reaches all of them, and the writer knows without comparing values which
// objects still name it. Every change goes through edit(), which gives the entry a new version:
// the renderer's cache uploads a material again exactly when its version is not the one it
// holds (render/MaterialBuffers.h).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lighting/Material.h"
#include "scene/Texture.h"

namespace shadelab::scene {

// A material: the lighting parameters and, optionally, a texture and maps.
struct SurfaceMaterial {
    lighting::Material params;
    SurfaceTexture texture; // optional: the texel multiplies rd and ra
    SurfaceMaps maps;       // optional: normal, specular, roughness, emissive, occlusion
    bool operator==(const SurfaceMaterial&) const = default;
};

// An index into the scene's MaterialTable; it stays valid for as long as the table lives (no
// entry is ever removed). Id 0 is the default material that every table starts with: what a
// group or an object made in code holds until it is given another.
using MaterialId = std::uint32_t;
inline constexpr MaterialId defaultMaterial = 0;

class MaterialTable {
public:
    MaterialTable();

    // A new entry; `name` empty makes it an inline one (an object's own).
    MaterialId add(SurfaceMaterial material, std::string name = {});

    const SurfaceMaterial& operator[](MaterialId id) const { return entries_.at(id).material; }
    // The name a file's "materials" gives it; empty for an inline material.
    const std::string& name(MaterialId id) const { return entries_.at(id).name; }
    bool isNamed(MaterialId id) const { return !name(id).empty(); }
    // Changes with every edit. Versions are unique in the whole process, not only in this
    // table, so a cache that outlives a scene (or meets an undo's copy of it) never takes one
    // table's entry for another's.
    std::uint64_t version(MaterialId id) const { return entries_.at(id).version; }

    // The entry to change, with a new version from now on.
    SurfaceMaterial& edit(MaterialId id);

    // Applies `change` to every entry's parameters; those it changes get new versions.
    void changeEach(const std::function<void(lighting::Material&)>& change);

    // The named material called `name`, if the table has one.
    std::optional<MaterialId> find(std::string_view name) const;
    // The named materials' ids, in the order of their names (the file's "materials" order).
    std::vector<MaterialId> namedIds() const;

    std::size_t size() const { return entries_.size(); }

    // Whether both hold the same materials under the same names (versions aside).
    bool sameContents(const MaterialTable& other) const;

private:
    struct Entry {
        std::string name;
        SurfaceMaterial material;
        std::uint64_t version = 0;
    };
    std::vector<Entry> entries_;
};

} // namespace shadelab::scene
