// SPDX-License-Identifier: MIT
// Animated GIFs: libimagequant chooses the palette, giflib writes the file (see GifFile.h).

#include "io/GifFile.h"

#include <gif_lib.h>
#include <libimagequant.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "io/AtomicFile.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

struct AttrDeleter {
    void operator()(liq_attr* a) const { liq_attr_destroy(a); }
};
struct HistogramDeleter {
    void operator()(liq_histogram* h) const { liq_histogram_destroy(h); }
};
struct ImageDeleter {
    void operator()(liq_image* i) const { liq_image_destroy(i); }
};
struct ResultDeleter {
    void operator()(liq_result* r) const { liq_result_destroy(r); }
};
struct MapDeleter {
    void operator()(ColorMapObject* m) const { GifFreeMapObject(m); }
};

// A frame's pixels with alpha forced to 255: a GIF has no partial transparency, and a
// transparent palette entry would show the page behind the picture.
std::vector<std::uint8_t> opaquePixels(const Image& image) {
    std::vector<std::uint8_t> pixels = image.bytes();
    for (std::size_t i = 3; i < pixels.size(); i += 4) {
        pixels[i] = 255;
    }
    return pixels;
}

// libimagequant reads the pixels while the liq_image lives; they stay in `pixels`.
struct QuantImage {
    std::vector<std::uint8_t> pixels;
    std::unique_ptr<liq_image, ImageDeleter> image;
};

QuantImage quantImage(liq_attr* attr, const Image& frame) {
    QuantImage q{opaquePixels(frame), nullptr};
    // Gamma 0 is libimagequant's default, sRGB's: the frames are sRGB-encoded PNG pixels.
    q.image.reset(liq_image_create_rgba(attr, q.pixels.data(), frame.width(), frame.height(), 0));
    if (!q.image) {
        throw IoError("libimagequant refused a " + std::to_string(frame.width()) + "x" +
                      std::to_string(frame.height()) + " frame");
    }
    return q;
}

int writeToSink(GifFileType* gif, const GifByteType* data, int size) {
    auto* sink = static_cast<FileSink*>(gif->UserData);
    return sink->write(data, static_cast<std::size_t>(size)) ? size : 0;
}

// A GIF colour table has a power-of-two size, 2 to 256; the unused entries are black.
std::unique_ptr<ColorMapObject, MapDeleter> colorMapOf(const liq_palette& palette) {
    int size = 2;
    while (size < static_cast<int>(palette.count)) {
        size *= 2;
    }
    std::vector<GifColorType> colors(static_cast<std::size_t>(size), GifColorType{0, 0, 0});
    for (unsigned i = 0; i < palette.count; ++i) {
        colors[i] = {palette.entries[i].r, palette.entries[i].g, palette.entries[i].b};
    }
    return std::unique_ptr<ColorMapObject, MapDeleter>(GifMakeMapObject(size, colors.data()));
}

// One palette for every frame, from a histogram of them all.
std::unique_ptr<liq_result, ResultDeleter> quantize(liq_attr* attr, const GifAnimation& animation) {
    const std::unique_ptr<liq_histogram, HistogramDeleter> histogram(liq_histogram_create(attr));
    for (int i = 0; i < animation.frameCount; ++i) {
        const QuantImage q = quantImage(attr, animation.frame(i));
        if (liq_histogram_add_image(histogram.get(), attr, q.image.get()) != LIQ_OK) {
            throw IoError("libimagequant could not count the colours of frame " +
                          std::to_string(i));
        }
    }
    liq_result* result = nullptr;
    if (liq_histogram_quantize(histogram.get(), attr, &result) != LIQ_OK) {
        throw IoError("libimagequant could not choose a palette");
    }
    return std::unique_ptr<liq_result, ResultDeleter>(result);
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

bool putFrame(GifFileType* gif, liq_result* result, const Image& frame, int delay, liq_attr* attr) {
    const QuantImage q = quantImage(attr, frame);
    std::vector<GifByteType> indices(static_cast<std::size_t>(frame.width()) *
                                     static_cast<std::size_t>(frame.height()));
    if (liq_write_remapped_image(result, q.image.get(), indices.data(), indices.size()) != LIQ_OK) {
        return false;
    }
    // Read after the remap: libimagequant's last refinement of the colours is for this frame.
    const auto map = colorMapOf(*liq_get_palette(result));
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = delay;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const std::size_t length = EGifGCBToExtension(&control, extension);
    if (!map ||
        EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) !=
            GIF_OK ||
        EGifPutImageDesc(gif, 0, 0, frame.width(), frame.height(), false, map.get()) != GIF_OK) {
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

bool writeFrames(FileSink& sink, const GifAnimation& animation, liq_attr* attr) {
    const auto result = quantize(attr, animation);
    liq_set_dithering_level(result.get(), animation.dithering);
    const Image first = animation.frame(0);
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
    bool ok = EGifPutScreenDesc(gif, first.width(), first.height(), 8, 0, nullptr) == GIF_OK &&
              putLoopExtension(gif);
    for (int i = 0; ok && i < animation.frameCount; ++i) {
        const Image frame = i == 0 ? first : animation.frame(i);
        if (frame.width() != first.width() || frame.height() != first.height()) {
            throw IoError("frame " + std::to_string(i) + " is not the size of frame 0");
        }
        ok = putFrame(gif, result.get(), frame, gifDelayOf(i, animation.fps), attr);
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
    const std::unique_ptr<liq_attr, AttrDeleter> attr(liq_attr_create());
    liq_set_max_colors(attr.get(), 256);
    // What `frame` or libimagequant threw is kept and thrown again once the temporary file is
    // gone, so the caller sees the real reason and the target is left as it was.
    std::exception_ptr failure;
    try {
        writeChecked(file, "GIF", [&](FileSink& sink) {
            try {
                return writeFrames(sink, animation, attr.get());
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
