// SPDX-License-Identifier: MIT
#pragma once
// MP4 files through Debian's `ffmpeg` program (found on PATH, run as a child process; nothing
// of it is linked in): H.264 (libx264) in yuv420p, which every player and slide program reads.

#include <filesystem>
#include <optional>

namespace shadelab::app {

// The ffmpeg program on PATH, or nothing when it is not installed.
std::optional<std::filesystem::path> findFfmpeg();

// Encodes the numbered PNGs `frames` ("dir/frame-%04d.png", 0 to count - 1) at `fps` into
// `output`, through a temporary file beside it that is renamed when ffmpeg succeeded and
// removed otherwise, so `output` is the old file or the complete new one. An odd width or
// height is padded by one black pixel (yuv420p needs even sides). Throws std::runtime_error
// with ffmpeg's last message line when it fails, or Interrupted (Interrupt.h) when a Ctrl+C
// stopped it.
void encodeMp4(const std::filesystem::path& ffmpeg, const std::filesystem::path& frames, int count,
               double fps, const std::filesystem::path& output);

} // namespace shadelab::app
