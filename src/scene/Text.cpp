// SPDX-License-Identifier: MIT
// Quoting untrusted text in messages (see Text.h).

#include "scene/Text.h"

#include <array>

namespace shadelab::scene {
namespace {

// The length of the valid UTF-8 sequence that starts at `at`, or 0 when none does. Overlong
// forms and surrogates count as invalid, as in the JSON parser, so what passes here is what a
// terminal shows as one character.
std::size_t utf8Length(std::string_view text, std::size_t at) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    std::size_t length = 0;
    unsigned char low = 0x80, high = 0xBF; // the allowed range of the second byte
    if (lead < 0x80) {
        return 1;
    } else if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        low = lead == 0xE0 ? 0xA0 : 0x80;
        high = lead == 0xED ? 0x9F : 0xBF;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        low = lead == 0xF0 ? 0x90 : 0x80;
        high = lead == 0xF4 ? 0x8F : 0xBF;
    } else {
        return 0;
    }
    if (at + length > text.size() || byte(at + 1) < low || byte(at + 1) > high) {
        return 0;
    }
    for (std::size_t i = 2; i < length; ++i) {
        if ((byte(at + i) & 0xC0) != 0x80) {
            return 0;
        }
    }
    return length;
}

} // namespace

std::string truncateUtf8(std::string_view text, std::size_t maxBytes) {
    if (text.size() <= maxBytes) {
        return std::string(text);
    }
    std::size_t cut = maxBytes;
    // Walk back over continuation bytes so the cut falls between characters; a character has
    // at most three, so invalid input cannot make this walk far.
    while (cut > 0 && maxBytes - cut < 3 &&
           (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) {
        --cut;
    }
    return std::string(text.substr(0, cut)) + "\u2026";
}

std::string escapeControls(std::string_view text) {
    static constexpr std::array<char, 16> hex{'0', '1', '2', '3', '4', '5', '6', '7',
                                              '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        const std::size_t length = utf8Length(text, i);
        if (length > 1 && !(c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0)) {
            out.append(text.substr(i, length)); // a printable multi-byte character
            i += length;
            continue;
        }
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == 0x1B) {
            out += "\\e";
        } else if (c < 0x20 || c >= 0x7F) {
            // C0 and C1 controls, DEL, and bytes of no valid character.
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 0xF];
            if (length == 2) {
                out += "\\x";
                const auto d = static_cast<unsigned char>(text[i + 1]);
                out += hex[d >> 4];
                out += hex[d & 0xF];
                ++i;
            }
        } else {
            out += static_cast<char>(c);
        }
        ++i;
    }
    return out;
}

std::string printableWord(std::string_view text, std::size_t maxBytes) {
    return escapeControls(truncateUtf8(text, maxBytes));
}

} // namespace shadelab::scene
