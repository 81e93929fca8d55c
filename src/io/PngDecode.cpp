// SPDX-License-Identifier: MIT
// PNG by libpng (see Decoders.h). Every bit depth and colour type becomes 8-bit RGBA the way
// the texture path always read them: palette and low-bit grey expanded, tRNS as alpha, 16-bit
// samples cut to their high byte, grey copied to RGB, opaque alpha added; interlaced images
// are de-interlaced. No gamma is applied (gAMA, sRGB and iCCP chunks are not acted on).

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/Decoders.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

struct Reader {
    std::span<const std::uint8_t> bytes;
    std::size_t at = 0;
    char error[200] = {}; // libpng's message; plain storage, as longjmp skips destructors
};

void readBytes(png_structp png, png_bytep out, png_size_t length) {
    auto* reader = static_cast<Reader*>(png_get_io_ptr(png));
    if (length > reader->bytes.size() - reader->at) {
        png_error(png, "the file ends early (truncated)");
    }
    std::memcpy(out, reader->bytes.data() + reader->at, length);
    reader->at += length;
}

[[noreturn]] void onError(png_structp png, png_const_charp message) {
    auto* reader = static_cast<Reader*>(png_get_error_ptr(png));
    std::strncpy(reader->error, message, sizeof reader->error - 1);
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {} // benign: an unknown chunk, a bad CRC of one

// Deflate turns one byte into at most 1032 (a 258-byte match in two bits is its best), so an
// image whose rows need more than that from the bytes the file has left is truncated for
// certain. Refusing it here, before the rows are allocated, keeps the work in proportion to
// the file: a 335-byte file that claims 8000 x 8000 16-bit RGBA would otherwise cost 512 MB.
void checkDeflateBound(png_structp png, png_infop pngInfo, const Reader& reader) {
    constexpr unsigned long long deflateRatio = 1032;
    const unsigned long long height = png_get_image_height(png, pngInfo);
    const unsigned long long rowBytes = png_get_rowbytes(png, pngInfo);
    const bool interlaced = png_get_interlace_type(png, pngInfo) != PNG_INTERLACE_NONE;
    // Each row is its filter byte and its samples (an interlaced image has more filter bytes,
    // so this is a floor for it too).
    const unsigned long long needed = height * (rowBytes + (interlaced ? 0 : 1));
    const unsigned long long left = reader.bytes.size() - reader.at;
    if (needed > deflateRatio * left + deflateRatio) {
        char message[sizeof reader.error];
        std::snprintf(message, sizeof message,
                      "the header's %lux%lu needs %llu bytes of image data, more than deflate "
                      "can make from the %llu bytes left in the file: it is truncated",
                      static_cast<unsigned long>(png_get_image_width(png, pngInfo)),
                      static_cast<unsigned long>(height), needed, left);
        png_error(png, message);
    }
}

void sizeRows(ImageInfo& info, std::vector<std::uint8_t>& pixels, std::vector<png_bytep>& rows) {
    const auto width = static_cast<std::size_t>(info.width);
    pixels.resize(width * static_cast<std::size_t>(info.height) * 4);
    rows.resize(static_cast<std::size_t>(info.height));
    for (std::size_t y = 0; y < rows.size(); ++y) {
        rows[y] = pixels.data() + y * width * 4;
    }
}

// libpng reports errors by longjmp: nothing here may need a destructor between setjmp and the
// end, so the caller owns the pixels and row pointers, which are sized from the header
// before any row is read.
bool decodeInto(Reader& reader, ImageInfo& info, std::vector<std::uint8_t>& pixels,
                std::vector<png_bytep>& rows, bool headerOnly) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, onError, onWarning);
    if (png == nullptr) {
        std::strcpy(reader.error, "out of memory");
        return false;
    }
    png_infop pngInfo = png_create_info_struct(png);
    if (pngInfo == nullptr || setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &pngInfo, nullptr);
        return false;
    }
    png_set_read_fn(png, &reader, readBytes);
    // The header alone allocates nothing, so it reads any size: the loader's own limit then
    // names it ("20000x20000, more than 8192 pixels on a side"). Decoding refuses past ours.
    if (!headerOnly) {
        png_set_user_limits(png, maxDecodedSide, maxDecodedSide);
    }
    png_read_info(png, pngInfo);
    info.width = static_cast<int>(png_get_image_width(png, pngInfo));
    info.height = static_cast<int>(png_get_image_height(png, pngInfo));
    if (!headerOnly) {
        checkDeflateBound(png, pngInfo, reader);
        png_set_expand(png);
        png_set_strip_16(png);
        png_set_gray_to_rgb(png);
        png_set_add_alpha(png, 0xFF, PNG_FILLER_AFTER);
        png_set_interlace_handling(png);
        png_read_update_info(png, pngInfo);
        if (png_get_rowbytes(png, pngInfo) != static_cast<png_size_t>(info.width) * 4) {
            png_error(png, "unexpected row size after conversion to RGBA");
        }
        sizeRows(info, pixels, rows);
        png_read_image(png, rows.data());
        png_read_end(png, nullptr);
    }
    png_destroy_read_struct(&png, &pngInfo, nullptr);
    return true;
}

} // namespace

ImageInfo pngInfo(std::span<const std::uint8_t> bytes) {
    Reader reader{bytes};
    ImageInfo info;
    std::vector<std::uint8_t> pixels;
    std::vector<png_bytep> rows;
    if (!decodeInto(reader, info, pixels, rows, true)) {
        throw IoError(std::string("corrupt PNG header (") + reader.error + ")");
    }
    return info;
}

Image decodePng(std::span<const std::uint8_t> bytes) {
    Reader reader{bytes};
    ImageInfo info;
    std::vector<std::uint8_t> pixels;
    std::vector<png_bytep> rows;
    if (!decodeInto(reader, info, pixels, rows, false)) {
        throw IoError(std::string("corrupt PNG data (") + reader.error + ")");
    }
    return Image(info.width, info.height, std::move(pixels));
}

} // namespace shadelab::io
