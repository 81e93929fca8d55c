// SPDX-License-Identifier: MIT
// Reading one map statement of a material library (see MtlMapText.h).

#include "geometry/MtlMapText.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "geometry/FloatText.h"
#include "geometry/TextLines.h"

namespace shadelab::geometry {
namespace {

struct OptionReader {
    const std::vector<std::string_view>& words;
    std::size_t lineNumber;
    std::string option; // lower case, as the messages show it
    std::string statement;
    std::size_t i; // the next word

    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("line " + std::to_string(lineNumber) + ": option '" + option +
                                 "' of '" + statement + "' " + what);
    }
    // The word after the option, which must not be the last word (that is the file).
    std::string_view value(const char* what) {
        if (i + 1 >= words.size()) {
            fail("needs " + std::string(what) + " before the file name");
        }
        return words[i++];
    }
    float number() {
        const std::string_view word = value("a number");
        const std::optional<float> v = mtlNumber(word);
        if (!v) {
            fail("needs a number, not " + shownWord(word));
        }
        return *v;
    }
    bool onOff() {
        const std::string_view word = value("on or off");
        const std::string v = lowerWord(word);
        if (v != "on" && v != "off") {
            fail("is on or off, not " + shownWord(word));
        }
        return v == "on";
    }
    // -o, -s and -t take u and optionally v and w; the rest keep `fill` (0 or 1).
    std::vector<float> upToThree() {
        std::vector<float> out;
        while (out.size() < 3 && i < words.size() && mtlNumber(words[i])) {
            out.push_back(*mtlNumber(words[i++]));
        }
        if (out.empty()) {
            fail("needs 1 to 3 numbers (u [v [w]])");
        }
        return out;
    }
    // The option and the words it took, as written, for the caller's warning.
    std::string written(std::size_t from) const {
        std::string text;
        for (std::size_t k = from; k < i; ++k) {
            text += (text.empty() ? "" : " ") + std::string(words[k]);
        }
        return text;
    }
};

bool allAre(const std::vector<float>& values, float identity) {
    return std::all_of(values.begin(), values.end(), [&](float v) { return v == identity; });
}

} // namespace

std::string lowerWord(std::string_view word) {
    std::string out(word);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::optional<float> mtlNumber(std::string_view word) {
    const char* first = word.data();
    const char* last = word.data() + word.size();
    if (!word.empty() && word.front() == '+') {
        ++first;
    }
    const ParsedDouble parsed = parseDouble(first, last);
    if (parsed.error != std::errc() || parsed.end != last || !std::isfinite(parsed.value) ||
        std::abs(parsed.value) > 3.0e38) {
        return std::nullopt;
    }
    return static_cast<float>(parsed.value);
}

MtlMap parseMtlMap(std::string_view line, const std::vector<std::string_view>& words,
                   std::size_t lineNumber) {
    MtlMap map;
    map.statement = std::string(words[0]);
    map.line = lineNumber;
    OptionReader in{words, lineNumber, {}, map.statement, 1};
    while (in.i < words.size() && words[in.i].size() > 1 && words[in.i][0] == '-') {
        const std::size_t from = in.i;
        in.option = lowerWord(words[in.i++]);
        const std::string& o = in.option;
        bool changes = true; // whether the values differ from the option's default
        if (o == "-bm") {
            map.bumpMultiplier = in.number();
            continue;
        } else if (o == "-clamp") {
            map.clamp = in.onOff();
            continue;
        } else if (o == "-imfchan") {
            const std::string_view word = in.value("a channel");
            const std::string c = lowerWord(word);
            if (c.size() != 1 || std::string_view("rgbmlz").find(c[0]) == std::string_view::npos) {
                in.fail("is one of r, g, b, m, l and z, not " + shownWord(word));
            }
            map.channel = c[0];
            continue;
        } else if (o == "-o" || o == "-t") {
            changes = !allAre(in.upToThree(), 0.0f);
        } else if (o == "-s") {
            changes = !allAre(in.upToThree(), 1.0f);
        } else if (o == "-mm") {
            const float base = in.number(), gain = in.number();
            changes = base != 0.0f || gain != 1.0f;
        } else if (o == "-blendu" || o == "-blendv") {
            changes = !in.onOff();
        } else if (o == "-cc") {
            changes = in.onOff();
        } else if (o == "-boost" || o == "-texres") {
            in.number();
        } else if (o == "-type") {
            in.value("a type");
        } else {
            throw std::runtime_error("line " + std::to_string(lineNumber) + ": unknown option " +
                                     shownWord(o) + " of '" + map.statement + "'");
        }
        if (changes) {
            map.ignored.push_back(in.written(from));
        }
    }
    if (in.i >= words.size()) {
        throw std::runtime_error("line " + std::to_string(lineNumber) + ": '" + map.statement +
                                 "' needs the name of an image file");
    }
    // The rest of the line, spaces included: file names may hold them.
    const auto at = static_cast<std::size_t>(words[in.i].data() - line.data());
    // afterFirstWord drops the statement itself, and the comment and spaces around the name.
    map.file = std::string(afterFirstWord("map " + std::string(line.substr(at))));
    // Windows exporters write "textures\wood.png"; mainstream loaders read it as a folder.
    std::replace(map.file.begin(), map.file.end(), '\\', '/');
    return map;
}

} // namespace shadelab::geometry
