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
namespace {

void checkDirectory(const std::filesystem::path& file) {
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw IoError(file.string() + ": is a directory; give a file name, e.g. " +
                      (file / "out.png").string());
    }
    if (!std::filesystem::is_directory(dir, ec)) {
        throw IoError(file.string() + ": cannot write: the directory " + dir.string() +
                      " does not exist; create it or choose another -o");
    }
}

// The one way files get written (AtomicFile.h), after the checks that give the clearest
// messages for the common mistakes.
void writeChecked(const std::filesystem::path& file, const char* what,
                  const std::function<bool(FileSink&)>& body) {
    checkDirectory(file);
    writeAtomically(file, what, body);
}

} // namespace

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
