// SPDX-License-Identifier: MIT
// make-textures DIR: writes every image of the built-in scenes under DIR (scenes/), as
// `make textures` does. The images are the project's own, made by TextureGenerator.cpp.

#include <cstdio>
#include <exception>
#include <filesystem>

#include "TextureGenerator.h"
#include "io/PngFile.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make-textures DIR   (DIR is scenes/)\n");
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir / "textures");
        for (const auto& texture : shadelab::tools::generatedTextures()) {
            const auto image = texture.make();
            shadelab::io::writePng(dir / texture.fileName, image);
            std::printf("make-textures: %s (%dx%d)\n", texture.fileName.c_str(), image.width(),
                        image.height());
        }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "make-textures: error: %s\n", error.what());
        return 1;
    }
    return 0;
}
