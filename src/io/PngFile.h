// SPDX-License-Identifier: MIT
#pragma once
// PNG files. Writing goes to a temporary file beside the target, then a rename, so the target
// is either the old file untouched or the complete new one: never half-written.

#include <filesystem>
#include <stdexcept>

#include "io/Image.h"

namespace shadelab::io {

class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws IoError naming the file and the reason. Leaves no temporary file behind.
void writePng(const std::filesystem::path& file, const Image& image);

// Throws IoError for a missing or malformed file. Always returns RGBA.
Image readPng(const std::filesystem::path& file);

// Writes `contents` atomically in the same way (for SVG and HTML figures).
void writeFileAtomically(const std::filesystem::path& file, const std::string& contents);

} // namespace shadelab::io
