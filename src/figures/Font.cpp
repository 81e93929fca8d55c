// SPDX-License-Identifier: MIT
#include "figures/Font.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include <stb_truetype.h>

namespace shadelab::figures {

struct Font::Data {
    std::vector<unsigned char> bytes; // stb_truetype reads the file in place, so it must live on
    stbtt_fontinfo info{};
    int ascent = 0, descent = 0; // font units
};

Font::Font(const std::filesystem::path& file) : data_(std::make_unique<Data>()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw FontError("cannot read the font " + file.string() +
                        "; install the Debian package fonts-dejavu-core");
    }
    data_->bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const int offset =
        data_->bytes.empty() ? -1 : stbtt_GetFontOffsetForIndex(data_->bytes.data(), 0);
    if (offset < 0 || stbtt_InitFont(&data_->info, data_->bytes.data(), offset) == 0) {
        throw FontError("the font " + file.string() +
                        " is not a TrueType font; reinstall fonts-dejavu-core");
    }
    int lineGap = 0;
    stbtt_GetFontVMetrics(&data_->info, &data_->ascent, &data_->descent, &lineGap);
}

Font::~Font() = default;

std::vector<char32_t> decodeUtf8(std::string_view text) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        const int length = c < 0x80         ? 1
                           : (c >> 5) == 6  ? 2
                           : (c >> 4) == 14 ? 3
                           : (c >> 3) == 30 ? 4
                                            : 0;
        if (length == 0 || i + static_cast<std::size_t>(length) > text.size()) {
            out.push_back(U'\uFFFD');
            ++i;
            continue;
        }
        char32_t cp = length == 1 ? c : c & (0x7F >> length);
        bool ok = true;
        for (int k = 1; k < length; ++k) {
            const auto next = static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]);
            ok = ok && (next >> 6) == 2;
            cp = (cp << 6) | (next & 0x3F);
        }
        out.push_back(ok ? cp : U'\uFFFD');
        i += ok ? static_cast<std::size_t>(length) : 1;
    }
    return out;
}

double Font::width(std::string_view text, double size) const {
    const float scale = stbtt_ScaleForMappingEmToPixels(&data_->info, static_cast<float>(size));
    const std::vector<char32_t> cps = decodeUtf8(text);
    double total = 0.0;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&data_->info, static_cast<int>(cps[i]), &advance, &bearing);
        total += advance * scale;
        if (i + 1 < cps.size()) {
            total += scale * stbtt_GetCodepointKernAdvance(&data_->info, static_cast<int>(cps[i]),
                                                           static_cast<int>(cps[i + 1]));
        }
    }
    return total;
}

double Font::ascent(double size) const {
    return data_->ascent * stbtt_ScaleForMappingEmToPixels(&data_->info, static_cast<float>(size));
}

double Font::descent(double size) const {
    return -data_->descent *
           stbtt_ScaleForMappingEmToPixels(&data_->info, static_cast<float>(size));
}

void Font::draw(io::Image& image, std::string_view text, double x, double y, double size,
                Color color, Anchor anchor) const {
    if (anchor != Anchor::Start) {
        x -= width(text, size) * (anchor == Anchor::Middle ? 0.5 : 1.0);
    }
    const float scale = stbtt_ScaleForMappingEmToPixels(&data_->info, static_cast<float>(size));
    const std::vector<char32_t> cps = decodeUtf8(text);
    // Whole-pixel baselines keep small text crisp; the pen keeps its fraction across glyphs.
    const int baseline = static_cast<int>(std::lround(y));
    double pen = x;
    for (std::size_t i = 0; i < cps.size(); ++i) {
        const int cp = static_cast<int>(cps[i]);
        const int originX = static_cast<int>(std::floor(pen));
        const auto shift = static_cast<float>(pen - originX);
        int w = 0, h = 0, xoff = 0, yoff = 0;
        unsigned char* bitmap = stbtt_GetCodepointBitmapSubpixel(&data_->info, scale, scale, shift,
                                                                 0.0f, cp, &w, &h, &xoff, &yoff);
        for (int by = 0; by < h; ++by) {
            for (int bx = 0; bx < w; ++bx) {
                const int px = originX + xoff + bx, py = baseline + yoff + by;
                const int coverage = bitmap[by * w + bx];
                if (coverage == 0 || px < 0 || py < 0 || px >= image.width() ||
                    py >= image.height()) {
                    continue;
                }
                const io::Rgba under = image.at(px, py);
                auto mix = [coverage](std::uint8_t a, std::uint8_t b) {
                    return static_cast<std::uint8_t>((a * (255 - coverage) + b * coverage + 127) /
                                                     255);
                };
                image.set(
                    px, py,
                    {mix(under.r, color.r), mix(under.g, color.g), mix(under.b, color.b), under.a});
            }
        }
        stbtt_FreeBitmap(bitmap, nullptr);
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&data_->info, cp, &advance, &bearing);
        pen += advance * scale;
        if (i + 1 < cps.size()) {
            pen += scale *
                   stbtt_GetCodepointKernAdvance(&data_->info, cp, static_cast<int>(cps[i + 1]));
        }
    }
}

std::vector<std::string> Font::wrap(std::string_view text, double size, double maxWidth) const {
    std::vector<std::string> lines;
    std::string line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string_view::npos) {
            end = text.size();
        }
        const std::string word(text.substr(start, end - start));
        start = end + 1;
        if (word.empty()) {
            continue;
        }
        const std::string candidate = line.empty() ? word : line + " " + word;
        if (!line.empty() && width(candidate, size) > maxWidth) {
            lines.push_back(line);
            line = word;
        } else {
            line = candidate;
        }
    }
    if (!line.empty()) {
        lines.push_back(line);
    }
    return lines;
}

} // namespace shadelab::figures
