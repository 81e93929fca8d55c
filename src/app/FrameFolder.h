// SPDX-License-Identifier: MIT
#pragma once
// The folder of an animation's numbered frames (frame-0000.png, frame-0001.png, ...) and the
// record of what made them (animate.txt), so that running the same command again renders only
// the frames that are missing. Every frame is written atomically (io/AtomicFile.h), so a frame
// file that exists is complete; the record makes sure it is a frame of the same animation.
//
// `animate -o frames/` writes here directly; `-o out.gif` and `-o out.mp4` render into
// `out.gif.frames/` first, encode from it and remove it.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shadelab::app {

// What decides the frames' pixels, as (option, value) pairs, e.g. {"--fps", "25"}.
using FrameSettings = std::vector<std::pair<std::string, std::string>>;

class FrameFolder {
public:
    FrameFolder(std::filesystem::path dir, FrameSettings settings);

    const std::filesystem::path& dir() const { return dir_; }
    std::filesystem::path frameFile(int frame) const;
    bool hasFrame(int frame) const;

    // Throws std::runtime_error, writing nothing, when `dir` is a file, when its parent does
    // not exist, or when it holds frames that another animation made (the message names the
    // first setting that differs) or that no record vouches for.
    void check() const;
    // Creates the folder if needed and writes the record; check() first.
    void open() const;
    // Removes frames 0 to frames - 1, the record and the folder (once it is empty).
    void remove(int frames) const;

private:
    std::filesystem::path dir_;
    FrameSettings settings_;
};

// The name of the record file inside the folder.
inline constexpr const char* frameRecordName = "animate.txt";

} // namespace shadelab::app
