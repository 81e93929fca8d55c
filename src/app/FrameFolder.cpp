// SPDX-License-Identifier: MIT
#include "app/FrameFolder.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/PngFile.h"

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* recordHeader = "# shadelab animate: the settings of these frames";

std::string recordText(const FrameSettings& settings) {
    std::string text = std::string(recordHeader) + "\n";
    for (const auto& [option, value] : settings) {
        text += option + " " + value + "\n";
    }
    return text;
}

// The record's (option, value) lines; the header and anything unreadable are skipped, so a
// damaged record differs from every settings list.
FrameSettings readRecord(const fs::path& file) {
    std::ifstream in(file);
    FrameSettings settings;
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t space = line.find(' ');
        if (line.rfind("--", 0) == 0 && space != std::string::npos) {
            settings.emplace_back(line.substr(0, space), line.substr(space + 1));
        }
    }
    return settings;
}

bool isFrameName(const std::string& name) {
    return name.rfind("frame-", 0) == 0 && name.size() > 4 &&
           name.compare(name.size() - 4, 4, ".png") == 0;
}

} // namespace

FrameFolder::FrameFolder(fs::path dir, FrameSettings settings)
    : dir_(std::move(dir)), settings_(std::move(settings)) {}

fs::path FrameFolder::frameFile(int frame) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", frame);
    return dir_ / name;
}

bool FrameFolder::hasFrame(int frame) const {
    std::error_code ec;
    return fs::is_regular_file(frameFile(frame), ec) && fs::file_size(frameFile(frame), ec) > 0;
}

void FrameFolder::check() const {
    std::error_code ec;
    const fs::path parent = dir_.parent_path().empty() ? "." : dir_.parent_path();
    if (!fs::is_directory(parent, ec)) {
        throw io::IoError(dir_.string() + ": cannot write: the directory " + parent.string() +
                          " does not exist; create it or choose another -o");
    }
    if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec)) {
        throw io::IoError(dir_.string() + ": is a file, not a folder of frames; remove it or "
                                          "choose another -o");
    }
    if (!fs::is_directory(dir_, ec)) {
        return; // a new folder
    }
    const fs::path record = dir_ / frameRecordName;
    if (!fs::exists(record, ec)) {
        for (const auto& entry : fs::directory_iterator(dir_, ec)) {
            if (isFrameName(entry.path().filename().string())) {
                throw io::IoError(dir_.string() + ": holds " + entry.path().filename().string() +
                                  " but no " + frameRecordName +
                                  " that says which animation made it; remove the frames or "
                                  "choose another -o");
            }
        }
        return;
    }
    const FrameSettings recorded = readRecord(record);
    for (std::size_t i = 0; i < settings_.size(); ++i) {
        const auto& [option, value] = settings_[i];
        if (i >= recorded.size() || recorded[i].first != option || recorded[i].second != value) {
            const std::string was =
                i < recorded.size() && recorded[i].first == option ? recorded[i].second : "?";
            throw io::IoError(dir_.string() + ": holds the frames of another animation (" + option +
                              " " + was + ", not " + value +
                              "); remove the folder to start again, or choose another -o");
        }
    }
    if (recorded.size() > settings_.size()) {
        throw io::IoError(dir_.string() + ": holds the frames of another animation (with " +
                          recorded[settings_.size()].first +
                          "); remove the folder to start again, or choose another -o");
    }
}

void FrameFolder::open() const {
    std::error_code ec;
    fs::create_directory(dir_, ec);
    if (ec) {
        throw io::IoError(dir_.string() + ": cannot create the folder: " + ec.message());
    }
    io::writeFileAtomically(dir_ / frameRecordName, recordText(settings_));
}

void FrameFolder::remove(int frames) const {
    std::error_code ec;
    for (int i = 0; i < frames; ++i) {
        fs::remove(frameFile(i), ec);
    }
    fs::remove(dir_ / frameRecordName, ec);
    fs::remove(dir_, ec); // only if empty: what else a user put there stays
}

} // namespace shadelab::app
