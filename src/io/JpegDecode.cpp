// SPDX-License-Identifier: MIT
// JPEG by libjpeg-turbo (see Decoders.h): baseline, progressive and arithmetic-coded files,
// grey, YCbCr, RGB, and CMYK or YCCK (as Photoshop writes them, inverted), all to RGBA.
// libjpeg only warns about corrupt entropy data and a file that ends early, filling the rest
// with grey; such a texture is refused here, with the library's words, instead of drawn.

// jpeglib.h uses size_t and FILE without including their headers.
#include <cstddef>
#include <cstdio>

#include <jpeglib.h>

#include <csetjmp>
#include <cstdio>
#include <string>
#include <vector>

#include "io/Decoders.h"
#include "io/PngFile.h"

namespace shadelab::io {
namespace {

// The error manager first, so libjpeg's pointer to it is also a pointer to this.
struct ErrorManager {
    jpeg_error_mgr base{};
    std::jmp_buf jump{};
    char message[JMSG_LENGTH_MAX] = {}; // the first error or warning
    bool warned = false;
};

[[noreturn]] void onError(j_common_ptr info) {
    auto* errors = reinterpret_cast<ErrorManager*>(info->err);
    (*info->err->format_message)(info, errors->message);
    std::longjmp(errors->jump, 1);
}

void onMessage(j_common_ptr info, int level) {
    auto* errors = reinterpret_cast<ErrorManager*>(info->err);
    if (level < 0 && !errors->warned) { // a warning (corrupt data); trace messages are >= 0
        errors->warned = true;
        (*info->err->format_message)(info, errors->message);
    }
}

void sizePixels(const jpeg_decompress_struct& info, std::vector<std::uint8_t>& pixels,
                std::vector<std::uint8_t>& row) {
    pixels.resize(static_cast<std::size_t>(info.output_width) * info.output_height * 4);
    row.resize(static_cast<std::size_t>(info.output_width) * 4);
}

// Inverted CMYK (Adobe's): the stored values are 255 - ink, so each channel is c * k / 255.
void cmykToRgba(std::uint8_t* out, const std::uint8_t* in, std::size_t width) {
    for (std::size_t x = 0; x < width; ++x, in += 4, out += 4) {
        const unsigned k = in[3];
        for (int c = 0; c < 3; ++c) {
            out[c] = static_cast<std::uint8_t>((in[c] * k + 127) / 255);
        }
        out[3] = 255;
    }
}

// Huffman coding spends at least one bit on each 8x8 block's DC value, and a sequential scan
// one more on its end-of-block code, so a file smaller than its blocks need is truncated for
// certain: refused before the decoder allocates its buffers (a progressive image's
// coefficients for the whole picture). Arithmetic coding has no such floor; those files are
// decoded, and stop at the first sign of missing data.
bool tooShortForItsBlocks(const jpeg_decompress_struct& info, std::size_t bytes, char* message,
                          std::size_t size) {
    if (info.arith_code) {
        return false;
    }
    unsigned long long blocks = 0;
    for (int c = 0; c < info.num_components; ++c) {
        const jpeg_component_info& component = info.comp_info[c];
        const auto across =
            (static_cast<unsigned long long>(info.image_width) * component.h_samp_factor +
             info.max_h_samp_factor * 8ull - 1) /
            (info.max_h_samp_factor * 8ull);
        const auto down =
            (static_cast<unsigned long long>(info.image_height) * component.v_samp_factor +
             info.max_v_samp_factor * 8ull - 1) /
            (info.max_v_samp_factor * 8ull);
        blocks += across * down;
    }
    const unsigned long long bits = blocks * (info.progressive_mode ? 1 : 2);
    if (bits / 8 <= bytes) {
        return false;
    }
    std::snprintf(message, size,
                  "the header's %ux%u is %llu blocks, which need at least %llu bytes; the file "
                  "has %zu: it is truncated",
                  info.image_width, info.image_height, blocks, bits / 8, bytes);
    return true;
}

// libjpeg reports errors by longjmp: nothing here may need a destructor between setjmp and the
// end, so the caller owns the buffers.
bool decodeInto(std::span<const std::uint8_t> bytes, ErrorManager& errors, ImageInfo& out,
                std::vector<std::uint8_t>& pixels, std::vector<std::uint8_t>& row,
                bool headerOnly) {
    jpeg_decompress_struct info{};
    info.err = jpeg_std_error(&errors.base);
    errors.base.error_exit = onError;
    errors.base.emit_message = onMessage;
    if (setjmp(errors.jump)) {
        jpeg_destroy_decompress(&info);
        return false;
    }
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, bytes.data(), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    out.width = static_cast<int>(info.image_width);
    out.height = static_cast<int>(info.image_height);
    if (out.width > maxDecodedSide || out.height > maxDecodedSide) {
        std::snprintf(errors.message, sizeof errors.message, "%d x %d is larger than %d a side",
                      out.width, out.height, maxDecodedSide);
        jpeg_destroy_decompress(&info);
        return false;
    }
    if (!headerOnly &&
        tooShortForItsBlocks(info, bytes.size(), errors.message, sizeof errors.message)) {
        jpeg_destroy_decompress(&info);
        return false;
    }
    if (!headerOnly) {
        const bool cmyk = info.jpeg_color_space == JCS_CMYK || info.jpeg_color_space == JCS_YCCK;
        info.out_color_space = cmyk ? JCS_CMYK : JCS_EXT_RGBA;
        jpeg_start_decompress(&info);
        sizePixels(info, pixels, row);
        const std::size_t stride = static_cast<std::size_t>(info.output_width) * 4;
        while (info.output_scanline < info.output_height) {
            std::uint8_t* target = pixels.data() + info.output_scanline * stride;
            JSAMPROW rows[1] = {cmyk ? row.data() : target};
            jpeg_read_scanlines(&info, rows, 1);
            if (cmyk) {
                cmykToRgba(target, row.data(), info.output_width);
            }
        }
        jpeg_finish_decompress(&info);
    }
    jpeg_destroy_decompress(&info);
    return !(errors.warned && !headerOnly);
}

} // namespace

ImageInfo jpegInfo(std::span<const std::uint8_t> bytes) {
    ErrorManager errors;
    ImageInfo info;
    std::vector<std::uint8_t> pixels, row;
    if (!decodeInto(bytes, errors, info, pixels, row, true)) {
        throw IoError(std::string("corrupt JPEG header (") + errors.message + ")");
    }
    return info;
}

Image decodeJpeg(std::span<const std::uint8_t> bytes) {
    ErrorManager errors;
    ImageInfo info;
    std::vector<std::uint8_t> pixels, row;
    if (!decodeInto(bytes, errors, info, pixels, row, false)) {
        throw IoError(std::string("corrupt JPEG data (") + errors.message + ")");
    }
    return Image(info.width, info.height, std::move(pixels));
}

} // namespace shadelab::io
