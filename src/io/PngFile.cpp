// SPDX-License-Identifier: MIT
#include "io/PngFile.h"

#include "io/AtomicFile.h"
#include "io/ImageDecode.h"
#include "io/PngEncode.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

namespace shadelab::io {
void writePng(const std::filesystem::path& file, const Image& image) {
    writeChecked(file, "PNG", [&](FileSink& out) {
        const std::vector<std::uint8_t> png = encodePng(image);
        if (png.empty()) {
            return false;
        }
        return out.write(png.data(), png.size());
    });
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& contents) {
    writeChecked(file, "file",
                 [&](FileSink& out) { return out.write(contents.data(), contents.size()); });
}

Image readPng(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw IoError(file.string() + ": cannot read PNG: " + std::strerror(errno));
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    try {
        return decodeImage(bytes);
    } catch (const IoError& ex) {
        throw IoError(file.string() + ": cannot read PNG: " + ex.what());
    }
}

} // namespace shadelab::io
