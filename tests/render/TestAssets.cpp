// SPDX-License-Identifier: MIT
#include "TestAssets.h"

#include <cstdlib>
#include <system_error>

#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

struct TemporaryFolder {
    std::filesystem::path path;
    TemporaryFolder() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "shadelab-assets-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            throw std::runtime_error("cannot create a temporary folder for test images");
        }
        path = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

} // namespace

const std::filesystem::path& assetDirectory() {
    static const TemporaryFolder folder;
    return folder.path;
}

std::filesystem::path writeAsset(const std::string& name, const io::Image& image) {
    const std::filesystem::path file = assetDirectory() / name;
    io::writePng(file, image);
    return file;
}

io::Image quadrants(int side) {
    io::Image image(side, side);
    const int half = side / 2;
    for (int y = 0; y < side; ++y) {
        for (int x = 0; x < side; ++x) {
            const bool right = x >= half, bottom = y >= half;
            io::Rgba c{255, 0, 0, 255};
            if (right && !bottom) {
                c = {0, 255, 0, 255};
            } else if (!right && bottom) {
                c = {0, 0, 255, 255};
            } else if (right && bottom) {
                c = {255, 255, 255, 255};
            }
            image.set(x, y, c);
        }
    }
    return image;
}

} // namespace shadelab::testing
