// SPDX-License-Identifier: MIT
// Animated GIFs: GifPalette.h chooses the palette and dithers, giflib writes the file
// (see GifFile.h).

#include "io/GifFile.h"

#include <gif_lib.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "io/GifPalette.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

struct MapDeleter {
    void operator()(ColorMapObject* m) const { GifFreeMapObject(m); }
};

int writeToSink(GifFileType* gif, const GifByteType* data, int size) {
    auto* sink = static_cast<FileSink*>(gif->UserData);
    return sink->write(data, static_cast<std::size_t>(size)) ? size : 0;
}

// A GIF colour table has a power-of-two size, 2 to 256; the unused entries are black.
std::unique_ptr<ColorMapObject, MapDeleter> colorMapOf(const std::vector<PaletteColor>& palette) {
    int size = 2;
    while (size < static_cast<int>(palette.size())) {
        size *= 2;
    }
    std::vector<GifColorType> colors(static_cast<std::size_t>(size), GifColorType{0, 0, 0});
    for (std::size_t i = 0; i < palette.size(); ++i) {
        colors[i] = {palette[i][0], palette[i][1], palette[i][2]};
    }
    return std::unique_ptr<ColorMapObject, MapDeleter>(GifMakeMapObject(size, colors.data()));
}

// One palette for every frame, from a histogram of them all.
std::vector<PaletteColor> paletteOf(const GifAnimation& animation) {
    PaletteHistogram histogram;
    for (int i = 0; i < animation.frameCount; ++i) {
        histogram.add(animation.frame(i));
    }
    return choosePalette(histogram, 256);
}

// Loop forever: the NETSCAPE2.0 application extension, which every viewer reads.
bool putLoopExtension(GifFileType* gif) {
    static const char application[] = "NETSCAPE2.0";
    const GifByteType forever[3] = {1, 0, 0}; // sub-block 1, loop count 0 (little-endian)
    return EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
           EGifPutExtensionBlock(gif, 11, application) == GIF_OK &&
           EGifPutExtensionBlock(gif, 3, forever) == GIF_OK &&
           EGifPutExtensionTrailer(gif) == GIF_OK;
}

bool putFrame(GifFileType* gif, PaletteMapper& mapper, const Image& frame, int delay,
              float dithering) {
    std::vector<GifByteType> indices = mapper.map(frame, dithering);
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = delay;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) !=
            GIF_OK ||
        EGifPutImageDesc(gif, 0, 0, frame.width(), frame.height(), false, nullptr) != GIF_OK) {
        return false;
    }
    for (int y = 0; y < frame.height(); ++y) {
        if (EGifPutLine(gif, indices.data() + static_cast<std::size_t>(y) * frame.width(),
                        frame.width()) != GIF_OK) {
            return false;
        }
    }
    return true;
}

bool writeFrames(FileSink& sink, const GifAnimation& animation) {
    PaletteMapper mapper(paletteOf(animation));
    const auto map = colorMapOf(mapper.palette());
    const Image first = animation.frame(0);
    if (!map) {
        return false;
    }
    int error = 0;
    GifFileType* gif = EGifOpen(&sink, writeToSink, &error);
    if (!gif) {
        return false;
    }
    // Closes the file on every path, and only once: EGifCloseFile frees `gif`.
    struct Closer {
        GifFileType* gif;
        ~Closer() {
            int ignored = 0;
            if (gif) {
                EGifCloseFile(gif, &ignored);
            }
        }
    } closer{gif};
    EGifSetGifVersion(gif, true); // GIF89a: delays and the loop need it
    bool ok = EGifPutScreenDesc(gif, first.width(), first.height(), 8, 0, map.get()) == GIF_OK &&
              putLoopExtension(gif);
    for (int i = 0; ok && i < animation.frameCount; ++i) {
        const Image frame = i == 0 ? first : animation.frame(i);
        if (frame.width() != first.width() || frame.height() != first.height()) {
            throw IoError("frame " + std::to_string(i) + " is not the size of frame 0");
        }
        ok = putFrame(gif, mapper, frame, gifDelayOf(i, animation.fps), animation.dithering);
    }
    closer.gif = nullptr;
    return EGifCloseFile(gif, &error) == GIF_OK && ok;
}

} // namespace

int gifDelayOf(int frame, double fps) {
    const auto at = [fps](int i) { return std::llround(i * 100.0 / fps); };
    const long long delay = at(frame + 1) - at(frame);
    return static_cast<int>(std::clamp(delay, 1LL, 65535LL));
}

void writeGif(const std::filesystem::path& file, const GifAnimation& animation) {
    if (animation.frameCount < 1) {
        throw IoError(file.string() + ": a GIF needs at least one frame");
    }
    // What `frame` threw is kept and thrown again once the temporary file is
    // gone, so the caller sees the real reason and the target is left as it was.
    std::exception_ptr failure;
    try {
        writeChecked(file, "GIF", [&](FileSink& sink) {
            try {
                return writeFrames(sink, animation);
            } catch (...) {
                failure = std::current_exception();
                return false;
            }
        });
    } catch (const IoError&) {
        if (failure) {
            std::rethrow_exception(failure);
        }
        throw;
    }
}

} // namespace shadelab::io
