// SPDX-License-Identifier: MIT
#include "scene/MaterialTable.h"

#include <algorithm>
#include <atomic>

namespace shadelab::scene {
namespace {

std::uint64_t nextVersion() {
    // One counter for every table: a version names one state of one entry, wherever it is.
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

} // namespace

MaterialTable::MaterialTable() {
    add(SurfaceMaterial{});
}

MaterialId MaterialTable::add(SurfaceMaterial material, std::string name) {
    entries_.push_back({std::move(name), std::move(material), nextVersion()});
    return static_cast<MaterialId>(entries_.size() - 1);
}

SurfaceMaterial& MaterialTable::edit(MaterialId id) {
    Entry& entry = entries_.at(id);
    entry.version = nextVersion();
    return entry.material;
}

void MaterialTable::changeEach(const std::function<void(lighting::Material&)>& change) {
    for (Entry& entry : entries_) {
        lighting::Material m = entry.material.params;
        change(m);
        if (!(m == entry.material.params)) {
            entry.material.params = m;
            entry.version = nextVersion();
        }
    }
}

std::optional<MaterialId> MaterialTable::find(std::string_view name) const {
    if (name.empty()) {
        return std::nullopt;
    }
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (entries_[i].name == name) {
            return static_cast<MaterialId>(i);
        }
    }
    return std::nullopt;
}

std::vector<MaterialId> MaterialTable::namedIds() const {
    std::vector<MaterialId> ids;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (!entries_[i].name.empty()) {
            ids.push_back(static_cast<MaterialId>(i));
        }
    }
    std::sort(ids.begin(), ids.end(),
              [this](MaterialId a, MaterialId b) { return name(a) < name(b); });
    return ids;
}

bool MaterialTable::sameContents(const MaterialTable& other) const {
    return std::equal(entries_.begin(), entries_.end(), other.entries_.begin(),
                      other.entries_.end(), [](const Entry& a, const Entry& b) {
                          return a.name == b.name && a.material == b.material;
                      });
}

} // namespace shadelab::scene
