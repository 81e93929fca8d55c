// SPDX-License-Identifier: MIT
#include "render/ModelFileInline.h"

#include <cctype>
#include <regex>
#include <sstream>

#include "render/ModelFileProgram.h"

namespace shadelab::render {
namespace {

constexpr const char* prefix = "shadelabF_";

bool identifierStart(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_';
}
bool identifierPart(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// The shader with its comments blanked (newlines kept), so braces and names in them count
// for nothing.
std::string withoutComments(const std::string& text) {
    std::string out = text;
    for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            for (; i < out.size() && out[i] != '\n'; ++i) {
                out[i] = ' ';
            }
        } else if (out[i] == '/' && out[i + 1] == '*') {
            std::size_t j = i;
            for (; j + 1 < out.size() && !(out[j] == '*' && out[j + 1] == '/'); ++j) {
                out[j] = out[j] == '\n' ? '\n' : ' ';
            }
            for (std::size_t k = j; k < std::min(out.size(), j + 2); ++k) {
                out[k] = ' ';
            }
            i = j + 1;
        }
    }
    return out;
}

} // namespace

std::set<std::string> topLevelNames(const std::string& shader) {
    std::set<std::string> names;
    for (const lighting::ModelFunction& f : lighting::glslFunctionDefinitions(shader)) {
        names.insert(f.name);
    }
    // The text at brace depth 0, where constants and structs are declared.
    const std::string text = withoutComments(shader);
    std::string outside;
    int depth = 0;
    for (char c : text) {
        if (c == '{') {
            ++depth;
            outside += ' ';
        } else if (c == '}') {
            depth = std::max(0, depth - 1);
            outside += ' ';
        } else {
            outside += depth == 0 ? c : ' ';
        }
    }
    static const std::regex constant(R"(\bconst\s+(?:(?:highp|mediump|lowp)\s+)?\w+\s+(\w+))");
    static const std::regex structure(R"(\bstruct\s+(\w+))");
    // A global that is not const, as BRDF Explorer's g_schlick.brdf declares its PI: a type at
    // the start of a declaration, then a name that no '(' follows.
    static const std::regex variable(
        R"((?:^|[;}\n])\s*(?:(?:highp|mediump|lowp)\s+)?(?:float|int|uint|bool|[biu]?vec[234]|)"
        R"(mat[234](?:x[234])?)\s+(\w+)\s*(?:=|;|\[|,))");
    for (const std::regex* r : {&constant, &structure, &variable}) {
        for (auto it = std::sregex_iterator(outside.begin(), outside.end(), *r);
             it != std::sregex_iterator(); ++it) {
            names.insert((*it)[1].str());
        }
    }
    return names;
}

std::string renameIdentifiers(const std::string& shader, const std::set<std::string>& names,
                              const std::string& with) {
    std::string out;
    out.reserve(shader.size() + 64);
    for (std::size_t i = 0; i < shader.size();) {
        if (!identifierStart(shader[i]) || (i > 0 && identifierPart(shader[i - 1]))) {
            out += shader[i++];
            continue;
        }
        std::size_t end = i;
        while (end < shader.size() && identifierPart(shader[end])) {
            ++end;
        }
        const std::string word = shader.substr(i, end - i);
        const bool member = i > 0 && shader[i - 1] == '.';
        out += (!member && names.count(word) != 0 ? with : std::string()) + word;
        i = end;
    }
    return out;
}

std::string inlinedModelFileUnit(const lighting::ModelFile& file) {
    const std::set<std::string> names = topLevelNames(file.shader);
    const auto renamed = [&](const std::string& name) {
        return names.count(name) != 0 ? prefix + name : name;
    };
    UnitNaming naming;
    naming.inlined = true;
    naming.shader = renameIdentifiers(file.shader, names, prefix);
    naming.brdf = renamed("BRDF");
    naming.lighting = renamed("lighting");
    naming.ambient = renamed("ambient");
    naming.fileLine = "#line " + std::to_string(inlinedFileLines + file.shaderFirstLine) + " " +
                      std::to_string(inlinedFileSource) + "\n";
    naming.entryLine = "#line " + std::to_string(inlinedEntryLines + 1) + " " +
                       std::to_string(inlinedEntrySource) + "\n";
    return composeModelFileUnit(file, naming);
}

void throwInlinedModelFileError(const lighting::ModelFile& file, const gl::ShaderError& error) {
    // Mesa: "S:LINE(COLUMN): error: message"; ANGLE: "ERROR: S:LINE: message".
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*error:\s*(.*)$)");
    static const std::regex angle(R"(^\s*ERROR:\s*(\d+):(\d+):\s*(.*)$)");
    std::istringstream lines(error.driverLog());
    std::string line;
    while (std::getline(lines, line)) {
        std::smatch m;
        long at = 0;
        int column = 1;
        std::string message;
        if (std::regex_match(line, m, mesa)) {
            at = std::stol(m[2]);
            column = std::stoi(m[3]);
            message = m[4];
        } else if (std::regex_match(line, m, angle)) {
            at = std::stol(m[2]);
            message = m[3];
        } else {
            continue;
        }
        // The file's own names, not their prefixed form, in what the user reads.
        message = std::regex_replace(message, std::regex(prefix), "");
        if (at > inlinedFileLines && at < inlinedEntryLines) {
            throw lighting::ModelFileError(file.fileName, static_cast<int>(at - inlinedFileLines),
                                           std::max(column, 1), message);
        }
        if (at > inlinedEntryLines) {
            const lighting::ModelFunction& entry = file.entry();
            throw lighting::ModelFileError(file.fileName, entry.line, entry.column,
                                           "shadelab cannot call " + entry.name + "(): " + message);
        }
    }
    throw error;
}

} // namespace shadelab::render
