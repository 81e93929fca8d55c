// SPDX-License-Identifier: MIT
#include "viewer/ModelFileWatcher.h"

#include <set>
#include <system_error>

namespace shadelab::viewer {

std::vector<std::shared_ptr<const lighting::ModelFile>>
ModelFileWatcher::changed(const std::vector<std::shared_ptr<const lighting::ModelFile>>& files) {
    std::vector<std::shared_ptr<const lighting::ModelFile>> out;
    std::set<std::filesystem::path> looked;
    for (const auto& file : files) {
        if (!file || !file->path.is_absolute() || !looked.insert(file->path).second) {
            continue;
        }
        std::error_code error;
        const auto time = std::filesystem::last_write_time(file->path, error);
        if (error) {
            continue;
        }
        const auto [it, first] = seen_.try_emplace(file->path, time);
        if (!first && it->second != time) {
            it->second = time;
            out.push_back(file);
        }
    }
    return out;
}

} // namespace shadelab::viewer
