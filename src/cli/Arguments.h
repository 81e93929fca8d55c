// SPDX-License-Identifier: MIT
#pragma once
// A small command-line parser: positionals, and options written "--name VALUE" or "--name=VALUE".
// Every mistake throws UsageError with one line that says what is wrong and how to fix it.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/Scene.h"

namespace shadelab::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct OptionSpec {
    std::string name; // "--size"; a short alias may follow in `alias`, e.g. "-o"
    std::string alias;
    bool takesValue = true;
};

class Arguments {
public:
    // `command` names the subcommand in messages, e.g. "render".
    Arguments(const std::string& command, const std::vector<std::string>& args,
              const std::vector<OptionSpec>& options, std::size_t maxPositionals);

    bool has(const std::string& name) const { return values_.count(name) != 0; }
    std::optional<std::string> value(const std::string& name) const; // the last one given
    // Every value given to a repeatable option, in order (pick's --at X,Y --at X,Y).
    std::vector<std::string> values(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return positionals_; }
    bool wantsHelp() const { return help_; }

private:
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> everyValue_;
    std::vector<std::string> positionals_;
    bool help_ = false;
};

// "WxH" -> size, each 1..maxImageDimension. `option` names the flag in the error.
scene::ImageSize parseSize(const std::string& text, const std::string& option);
// "a,b,c" -> {"a","b","c"}; empty items are an error.
std::vector<std::string> splitList(const std::string& text, const std::string& option);
// A finite number, else UsageError naming the option.
double parseNumber(const std::string& text, const std::string& option);

// A whole number in [min, max], else UsageError naming the option and the range.
int parseWholeNumber(const std::string& text, const std::string& option, int min, int max);
// `text` if it is one of `allowed`, else UsageError listing them, with a did-you-mean.
std::string choice(const std::string& text, const std::string& option,
                   const std::vector<std::string>& allowed);
// --samples N (MSAA), or `defaultSamples` when not given: 4 for figures and the viewer, 1
// for `render`, whose pixels are the ones the reference tests hold to the CPU renderer.
int parseSamples(const std::optional<std::string>& text, int defaultSamples);

// Nearest of `candidates` to `word` by edit distance, for "did you mean"; "" when none is close
// (scene/Suggestions.h).
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);
// "; did you mean 'X'?" for the close candidate X, or "" when none is close.
std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates);

} // namespace shadelab::cli
