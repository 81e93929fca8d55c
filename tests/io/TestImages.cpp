// SPDX-License-Identifier: MIT
// Writing the test images (see TestImages.h). libpng and libjpeg report errors by longjmp;
// these writers are given valid input only, so an error is a test failure (abort).

#include "TestImages.h"

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

// jpeglib.h uses size_t and FILE without including their headers.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

namespace shadelab::io::testing {
namespace {

// The pattern: a value in 0..255 per (x, y, channel), different in every channel.
int pattern(int x, int y, int c) {
    return (x * 7 + y * 13 + c * 71) % 256;
}

// A value in 0..255 at `depth` bits, and back: what a decoder that keeps the high bits gives.
int atDepth(int value, int depth) {
    return depth == 16 ? value * 257 : value >> (8 - depth);
}
int fromDepth(int value, int depth) {
    if (depth == 16) {
        return value >> 8;
    }
    const int top = (1 << depth) - 1;
    return value * 255 / top; // libpng expands low-bit grey by replicating bits, the same
}

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
    out->insert(out->end(), data, data + length);
}

void abortOnError(png_structp, png_const_charp message) {
    std::fprintf(stderr, "test image writer: %s\n", message);
    std::abort();
}

int channelsOf(int colorType) {
    switch (colorType) {
    case PNG_COLOR_TYPE_GRAY:
    case PNG_COLOR_TYPE_PALETTE:
        return 1;
    case PNG_COLOR_TYPE_GRAY_ALPHA:
        return 2;
    case PNG_COLOR_TYPE_RGB:
        return 3;
    default:
        return 4;
    }
}

} // namespace

std::vector<std::uint8_t> writePng(int colorType, int bitDepth, bool interlaced) {
    std::vector<std::uint8_t> out;
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, abortOnError, nullptr);
    png_infop info = png_create_info_struct(png);
    png_set_write_fn(png, &out, appendBytes, nullptr);
    png_set_IHDR(png, info, patternWidth, patternHeight, bitDepth, colorType,
                 interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    if (colorType == PNG_COLOR_TYPE_PALETTE) {
        // 16 entries, each a colour of the pattern's index and an alpha from tRNS.
        png_color palette[16];
        png_byte alpha[16];
        for (int i = 0; i < 16; ++i) {
            palette[i] = {static_cast<png_byte>(i * 16), static_cast<png_byte>(255 - i * 9),
                          static_cast<png_byte>(i * 5)};
            alpha[i] = static_cast<png_byte>(255 - i * 10);
        }
        png_set_PLTE(png, info, palette, 16);
        png_set_tRNS(png, info, alpha, 16, nullptr);
    }
    png_write_info(png, info);
    const int channels = channelsOf(colorType);
    const int passes = png_set_interlace_handling(png);
    const std::size_t rowBytes = png_get_rowbytes(png, info);
    std::vector<png_byte> row(rowBytes);
    for (int pass = 0; pass < passes; ++pass) {
        for (int y = 0; y < patternHeight; ++y) {
            std::memset(row.data(), 0, rowBytes);
            for (int x = 0; x < patternWidth; ++x) {
                for (int c = 0; c < channels; ++c) {
                    const int value = colorType == PNG_COLOR_TYPE_PALETTE
                                          ? (x + y) % 16
                                          : atDepth(pattern(x, y, c), bitDepth);
                    const int bit = (x * channels + c) * bitDepth;
                    if (bitDepth == 16) {
                        row[bit / 8] = static_cast<png_byte>(value >> 8);
                        row[bit / 8 + 1] = static_cast<png_byte>(value & 0xFF);
                    } else if (bitDepth == 8) {
                        row[bit / 8] = static_cast<png_byte>(value);
                    } else {
                        row[bit / 8] |= static_cast<png_byte>(value << (8 - bitDepth - bit % 8));
                    }
                }
            }
            png_write_row(png, row.data());
        }
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

std::uint8_t expectedPng(int colorType, int bitDepth, int x, int y, int c) {
    if (colorType == PNG_COLOR_TYPE_PALETTE) {
        const int i = (x + y) % 16;
        const int rgba[4] = {i * 16, 255 - i * 9, i * 5, 255 - i * 10};
        return static_cast<std::uint8_t>(rgba[c]);
    }
    const int channels = channelsOf(colorType);
    const bool hasAlpha = channels == 2 || channels == 4;
    if (c == 3) {
        return static_cast<std::uint8_t>(
            hasAlpha ? fromDepth(atDepth(pattern(x, y, channels - 1), bitDepth), bitDepth) : 255);
    }
    const int source = channels <= 2 ? 0 : c; // grey is copied to R, G and B
    return static_cast<std::uint8_t>(fromDepth(atDepth(pattern(x, y, source), bitDepth), bitDepth));
}

namespace {

// Blocks of 8 x 8 in one colour each, so quality-100 JPEG keeps them within a few levels.
int block(int x, int y, int c) {
    return ((x / 8) * 60 + (y / 8) * 35 + c * 80) % 200 + 28;
}

[[noreturn]] void abortOnJpegError(j_common_ptr info) {
    char message[JMSG_LENGTH_MAX];
    (*info->err->format_message)(info, message);
    std::fprintf(stderr, "test image writer: %s\n", message);
    std::abort();
}

} // namespace

std::vector<std::uint8_t> writeJpeg(JpegKind kind) {
    jpeg_compress_struct info{};
    jpeg_error_mgr errors{};
    info.err = jpeg_std_error(&errors);
    errors.error_exit = abortOnJpegError;
    jpeg_create_compress(&info);
    unsigned char* buffer = nullptr;
    unsigned long size = 0;
    jpeg_mem_dest(&info, &buffer, &size);
    info.image_width = patternWidth;
    info.image_height = patternHeight;
    info.input_components = kind == JpegKind::Grey ? 1 : kind == JpegKind::Cmyk ? 4 : 3;
    info.in_color_space = kind == JpegKind::Grey   ? JCS_GRAYSCALE
                          : kind == JpegKind::Cmyk ? JCS_CMYK
                                                   : JCS_RGB;
    jpeg_set_defaults(&info);
    jpeg_set_quality(&info, 100, TRUE);
    for (int c = 0; c < info.num_components; ++c) {
        info.comp_info[c].h_samp_factor = 1; // 4:4:4, so colour edges stay sharp
        info.comp_info[c].v_samp_factor = 1;
    }
    if (kind == JpegKind::Progressive) {
        jpeg_simple_progression(&info);
    }
    if (kind == JpegKind::Cmyk) {
        info.write_Adobe_marker = TRUE; // as Photoshop writes CMYK, with the values inverted
    }
    jpeg_start_compress(&info, TRUE);
    std::vector<JSAMPLE> row(static_cast<std::size_t>(patternWidth * info.input_components));
    while (info.next_scanline < info.image_height) {
        const int y = static_cast<int>(info.next_scanline);
        for (int x = 0; x < patternWidth; ++x) {
            for (int c = 0; c < info.input_components; ++c) {
                // CMYK: ink c of 255 - the colour, stored inverted: 255 - ink; K none.
                const int value =
                    kind == JpegKind::Cmyk ? (c == 3 ? 255 : block(x, y, c)) : block(x, y, c);
                row[static_cast<std::size_t>(x * info.input_components + c)] =
                    static_cast<JSAMPLE>(value);
            }
        }
        JSAMPROW rows[1] = {row.data()};
        jpeg_write_scanlines(&info, rows, 1);
    }
    jpeg_finish_compress(&info);
    jpeg_destroy_compress(&info);
    std::vector<std::uint8_t> out(buffer, buffer + size);
    std::free(buffer);
    return out;
}

std::uint8_t expectedJpeg(JpegKind kind, int x, int y, int c) {
    if (c == 3) {
        return 255;
    }
    return static_cast<std::uint8_t>(block(x, y, kind == JpegKind::Grey ? 0 : c));
}

} // namespace shadelab::io::testing
