// SPDX-License-Identifier: MIT
#include "GifFrames.h"

#include <gif_lib.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace shadelab::testing {
namespace {

bool isLoopForever(const SavedImage& image) {
    for (int i = 0; i + 1 < image.ExtensionBlockCount; ++i) {
        const ExtensionBlock& app = image.ExtensionBlocks[i];
        const ExtensionBlock& data = image.ExtensionBlocks[i + 1];
        if (app.Function == APPLICATION_EXT_FUNC_CODE && app.ByteCount == 11 &&
            std::memcmp(app.Bytes, "NETSCAPE2.0", 11) == 0 && data.ByteCount == 3 &&
            data.Bytes[0] == 1 && data.Bytes[1] == 0 && data.Bytes[2] == 0) {
            return true;
        }
    }
    return false;
}

} // namespace

GifFile readGif(const std::filesystem::path& file) {
    int error = 0;
    GifFileType* gif = DGifOpenFileName(file.c_str(), &error);
    if (!gif) {
        throw std::runtime_error(file.string() + ": " + GifErrorString(error));
    }
    if (DGifSlurp(gif) != GIF_OK) {
        const std::string why = GifErrorString(gif->Error);
        DGifCloseFile(gif, &error);
        throw std::runtime_error(file.string() + ": " + why);
    }
    GifFile result;
    io::Image canvas(gif->SWidth, gif->SHeight, io::Rgba{0, 0, 0, 255});
    for (int f = 0; f < gif->ImageCount; ++f) {
        const SavedImage& saved = gif->SavedImages[f];
        result.loops = result.loops || isLoopForever(saved);
        const ColorMapObject* map =
            saved.ImageDesc.ColorMap ? saved.ImageDesc.ColorMap : gif->SColorMap;
        GraphicsControlBlock control{};
        control.TransparentColor = NO_TRANSPARENT_COLOR;
        DGifSavedExtensionToGCB(gif, f, &control);
        const GifImageDesc& d = saved.ImageDesc;
        for (int y = 0; y < d.Height; ++y) {
            for (int x = 0; x < d.Width; ++x) {
                const int index = saved.RasterBits[y * d.Width + x];
                if (index == control.TransparentColor || !map || index >= map->ColorCount) {
                    continue;
                }
                const GifColorType c = map->Colors[index];
                canvas.set(d.Left + x, d.Top + y, io::Rgba{c.Red, c.Green, c.Blue, 255});
            }
        }
        result.frames.push_back({canvas, control.DelayTime});
    }
    DGifCloseFile(gif, &error);
    return result;
}

} // namespace shadelab::testing
