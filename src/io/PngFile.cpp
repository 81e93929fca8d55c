#include "io/PngFile.h"

#include "io/PngEncode.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <string>

#include <stb_image.h>

namespace shadelab::io {
namespace {

std::filesystem::path temporaryBeside(const std::filesystem::path& file) {
    std::random_device random;
    // Appending step by step sidesteps a GCC 12 false -Wrestrict on "." + std::string.
    std::string name(".");
    name += file.filename().string();
    name += ".tmp";
    name += std::to_string(random() % 1000000);
    return file.parent_path() / name;
}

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

// Moves the finished temporary file into place, or removes it and throws.
void commit(const std::filesystem::path& temporary, const std::filesystem::path& file) {
    std::error_code ec;
    std::filesystem::rename(temporary, file, ec);
    if (ec) {
        std::filesystem::remove(temporary, ec);
        throw IoError(file.string() + ": cannot write: " + ec.message() + "; choose another -o");
    }
}

// The one way files get written: into a temporary file beside the target, then renamed over
// it. `writeBody` returns false when it could not produce the contents.
void writeAtomically(const std::filesystem::path& file, const char* what,
                     const std::function<bool(std::ofstream&)>& writeBody) {
    checkDirectory(file);
    const std::filesystem::path temporary = temporaryBeside(file);
    {
        std::ofstream out(temporary, std::ios::binary);
        if (!out) {
            throw IoError(file.string() + ": cannot write: " + std::strerror(errno) +
                          "; check the directory's permissions or choose another -o");
        }
        const bool ok = writeBody(out);
        out.flush();
        if (!ok || !out) {
            out.close();
            std::error_code ec;
            std::filesystem::remove(temporary, ec);
            throw IoError(file.string() + ": cannot write the " + what + " (disk full?)");
        }
    }
    commit(temporary, file);
}

} // namespace

void writePng(const std::filesystem::path& file, const Image& image) {
    writeAtomically(file, "PNG", [&](std::ofstream& out) {
        const std::vector<std::uint8_t> png = encodePng(image);
        if (png.empty()) {
            return false;
        }
        out.write(reinterpret_cast<const char*>(png.data()),
                  static_cast<std::streamsize>(png.size()));
        return static_cast<bool>(out);
    });
}

void writeFileAtomically(const std::filesystem::path& file, const std::string& contents) {
    writeAtomically(file, "file", [&](std::ofstream& out) {
        out << contents;
        return static_cast<bool>(out);
    });
}

Image readPng(const std::filesystem::path& file) {
    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(file.string().c_str(), &width, &height, &channels, 4);
    if (pixels == nullptr) {
        throw IoError(file.string() + ": cannot read PNG: " + stbi_failure_reason());
    }
    std::vector<std::uint8_t> rgba(pixels, pixels + static_cast<std::size_t>(width) *
                                                        static_cast<std::size_t>(height) * 4);
    stbi_image_free(pixels);
    return Image(width, height, std::move(rgba));
}

} // namespace shadelab::io
