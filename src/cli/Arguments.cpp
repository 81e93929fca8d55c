// SPDX-License-Identifier: MIT
#include "cli/Arguments.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "scene/SceneLoader.h"
#include "scene/Suggestions.h"

namespace shadelab::cli {

Arguments::Arguments(const std::string& command, const std::vector<std::string>& args,
                     const std::vector<OptionSpec>& options, std::size_t maxPositionals) {
    std::vector<std::string> names;
    for (const OptionSpec& o : options) {
        names.push_back(o.name);
    }
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string arg = args[i];
        if (arg == "-h" || arg == "--help") {
            help_ = true;
            continue;
        }
        if (arg.size() > 1 && arg[0] == '-') {
            std::optional<std::string> inlineValue;
            if (const auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
                inlineValue = arg.substr(eq + 1);
                arg.resize(eq);
            }
            const auto spec =
                std::find_if(options.begin(), options.end(), [&](const OptionSpec& o) {
                    return o.name == arg || (!o.alias.empty() && o.alias == arg);
                });
            if (spec == options.end()) {
                const std::string best = nearest(arg, names);
                std::string hint = best.empty() ? "" : "; did you mean " + best + "?";
                throw UsageError(command + ": unknown option " + arg + hint + " (see shadelab " +
                                 command + " --help)");
            }
            if (!spec->takesValue) {
                values_[spec->name] = "";
                continue;
            }
            if (!inlineValue) {
                if (i + 1 >= args.size()) {
                    throw UsageError(command + ": option " + spec->name + " needs a value");
                }
                inlineValue = args[++i];
            }
            values_[spec->name] = *inlineValue;
            everyValue_[spec->name].push_back(*inlineValue);
            continue;
        }
        if (positionals_.size() >= maxPositionals) {
            throw UsageError(command + ": unexpected argument '" + arg + "' (see shadelab " +
                             command + " --help)");
        }
        positionals_.push_back(arg);
    }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) {
        return std::nullopt;
    }
    return it->second;
}

std::vector<std::string> Arguments::values(const std::string& name) const {
    const auto it = everyValue_.find(name);
    return it == everyValue_.end() ? std::vector<std::string>{} : it->second;
}

static std::optional<int> parseInt(std::string_view text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

scene::ImageSize parseSize(const std::string& text, const std::string& option) {
    const auto x = text.find('x');
    const std::optional<int> width =
        x == std::string::npos ? std::nullopt : parseInt(text.substr(0, x));
    const std::optional<int> height =
        x == std::string::npos ? std::nullopt : parseInt(std::string_view(text).substr(x + 1));
    if (!width || !height) {
        throw UsageError(option + " '" + text + "' is not WIDTHxHEIGHT; write e.g. " + option +
                         " 640x480");
    }
    if (*width < 1 || *height < 1 || *width > scene::maxImageDimension ||
        *height > scene::maxImageDimension) {
        throw UsageError(option + " " + text + " is out of range; each side must be 1 to " +
                         std::to_string(scene::maxImageDimension) + " pixels");
    }
    return {*width, *height};
}

std::vector<std::string> splitList(const std::string& text, const std::string& option) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        std::string item =
            text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (item.empty()) {
            throw UsageError(option + " '" + text + "' has an empty item; write e.g. " + option +
                             " a,b,c");
        }
        items.push_back(item);
        if (comma == std::string::npos) {
            return items;
        }
        start = comma + 1;
    }
}

double parseNumber(const std::string& text, const std::string& option) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        throw UsageError(option + " '" + text + "' is not a number");
    }
    return value;
}

int parseWholeNumber(const std::string& text, const std::string& option, int min, int max) {
    const double value = parseNumber(text, option);
    if (value < min || value > max || value != std::floor(value)) {
        throw UsageError(option + " '" + text + "' should be a whole number from " +
                         std::to_string(min) + " to " + std::to_string(max));
    }
    return static_cast<int>(value);
}

std::string choice(const std::string& text, const std::string& option,
                   const std::vector<std::string>& allowed) {
    for (const std::string& a : allowed) {
        if (a == text) {
            return a;
        }
    }
    std::string list;
    for (const std::string& a : allowed) {
        list += (list.empty() ? "" : ", ") + a;
    }
    // The shared rule (scene/Suggestions.h): a far guess ("filmic" is not "none") gets only the
    // list.
    const std::string guess = nearest(text, allowed);
    throw UsageError(option + " '" + text + "' is not one of " + list +
                     (guess.empty() ? "" : "; did you mean '" + guess + "'?"));
}

int parseSamples(const std::optional<std::string>& text, int defaultSamples) {
    // 1 to 16 covers every driver's MSAA; the framebuffer checks this GL's own limit.
    return text ? parseWholeNumber(*text, "--samples", 1, 16) : defaultSamples;
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
    return scene::nearestWord(word, candidates);
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string guess = nearest(word, candidates);
    return guess.empty() ? "" : "; did you mean '" + guess + "'?";
}

} // namespace shadelab::cli
