// SPDX-License-Identifier: MIT
#include "figures/CommandSupport.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace shadelab::figures {

FileFormat outputFormat(const std::string& file, const std::string& option, bool allowSvg) {
    std::string extension = std::filesystem::path(file).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".png") {
        return FileFormat::Png;
    }
    if (extension == ".svg" && allowSvg) {
        return FileFormat::Svg;
    }
    const std::string stem = std::filesystem::path(file).stem().string();
    const std::string example = stem.empty() ? "figure" : stem;
    throw cli::UsageError(option + " '" + file + "' must end in " +
                          (allowSvg ? ".svg or .png, e.g. " + option + " " + example + ".svg"
                                    : ".png, e.g. " + option + " " + example + ".png"));
}

} // namespace shadelab::figures
