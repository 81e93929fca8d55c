// SPDX-License-Identifier: MIT
#pragma once
// Helpers of the scene-error tests: where a snippet is in the text, and the check that an error
// is one line "t.json:LINE:COLUMN: PATH: problem; hint" holding the expected fragments.

#include <filesystem>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>

#include "scene/SceneLoader.h"

namespace shadelab::scene {

// "LINE:COLUMN" of the first character of the `occurrence`-th `needle` in `text` (1-based).
inline std::string at(const std::string& text, const std::string& needle, int occurrence = 1) {
    std::size_t offset = std::string::npos;
    for (int i = 0; i < occurrence; ++i) {
        offset = text.find(needle, offset == std::string::npos ? 0 : offset + 1);
        if (offset == std::string::npos) {
            ADD_FAILURE() << "test bug: " << needle << " not in the scene text";
            return "?";
        }
    }
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

inline std::string errorOf(const std::string& text, const std::filesystem::path& base = ".") {
    try {
        parseScene(text, "t.json", base);
    } catch (const SceneError& error) {
        return error.what();
    }
    ADD_FAILURE() << "the scene loaded, but an error was expected:\n" << text;
    return "";
}

// Checks the "t.json:LINE:COLUMN: PATH: " prefix and that the message holds every fragment.
inline void expectError(const std::string& text, const std::string& where, const std::string& path,
                        std::initializer_list<std::string> fragments,
                        const std::filesystem::path& base = ".") {
    const std::string message = errorOf(text, base);
    const std::string prefix = "t.json:" + where + ": " + path + ": ";
    EXPECT_EQ(message.substr(0, prefix.size()), prefix) << message;
    for (const std::string& fragment : fragments) {
        EXPECT_NE(message.find(fragment), std::string::npos)
            << "missing '" << fragment << "' in: " << message;
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
}

} // namespace shadelab::scene
