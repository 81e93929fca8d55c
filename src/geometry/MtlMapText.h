// SPDX-License-Identifier: MIT
#pragma once
// One map statement of a material library ("map_Ks -clamp on -s 2 2 1 shine.png"), read as
// plain data: the image it names and the options shadelab draws. Options that shadelab does
// not draw are kept as written, unless their values change nothing (`-s 1 1 1`), so that the
// caller can say once which ones it leaves out (docs/scene-format.md, "OBJ maps").

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadelab::geometry {

struct MtlMap {
    std::string statement; // as written: "map_Kd", "map_Bump", "norm", ...
    std::string file;      // as written, '\' read as '/'; empty: no map
    std::size_t line = 0;
    std::optional<float> bumpMultiplier; // -bm s
    std::optional<bool> clamp;           // -clamp on | off
    std::optional<char> channel;         // -imfchan r | g | b | m | l | z
    std::vector<std::string> ignored;    // e.g. "-o 0.5 0 0", "-mm 0.1 0.8"
    explicit operator bool() const { return !file.empty(); }
};

// Reads `line` (whose words are `words`, the first the statement). Throws std::runtime_error
// "line N: what is wrong" for an unknown option, an option without its values or with values
// of the wrong kind, or no file name.
MtlMap parseMtlMap(std::string_view line, const std::vector<std::string_view>& words,
                   std::size_t lineNumber);

// The word rules the MTL readers share: keys are written in mixed case by different exporters
// (map_Kd, map_kd, Map_Kd), and a number is a finite float, with an optional '+'.
std::string lowerWord(std::string_view word);
std::optional<float> mtlNumber(std::string_view word);

} // namespace shadelab::geometry
