// SPDX-License-Identifier: MIT
#pragma once
// What the figure commands share: command-named usage errors and output-file checks.
//
// Every figure command checks all of its arguments before it renders anything, so a bad
// argument costs no time and can leave no file behind.

#include <string>
#include <utility>

#include "cli/Arguments.h"

namespace shadelab::figures {

// Runs `parse`; a UsageError from the shared helpers (which do not know the command) comes
// out with "COMMAND: " in front, so every message names the command and the option.
template <class Parse> auto checkArguments(const std::string& command, Parse&& parse) {
    try {
        return std::forward<Parse>(parse)();
    } catch (const cli::UsageError& e) {
        const std::string message = e.what();
        if (message.rfind(command + ":", 0) == 0) {
            throw;
        }
        throw cli::UsageError(command + ": " + message);
    }
}

enum class FileFormat { Png, Svg };

inline constexpr int maxSheetPixels = 16384; // keeps a figure a size that PNG viewers open

// The format that `file`'s extension names: .png, or .svg where allowed; otherwise UsageError.
FileFormat outputFormat(const std::string& file, const std::string& option, bool allowSvg);

} // namespace shadelab::figures
