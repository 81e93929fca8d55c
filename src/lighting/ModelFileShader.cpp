// SPDX-License-Identifier: MIT
// The top-level functions of a model file's shader section, found without compiling it: which
// of BRDF() and lighting() it defines, and where, so a mistake names the file's own line. The
// GLSL itself is the compiler's to judge (render/ModelFileProgram.h).
#include <cctype>
#include <string>
#include <vector>

#include "lighting/ModelFile.h"

namespace shadelab::lighting {
namespace {

struct GlslToken {
    std::string text;
    int line;   // within the file
    int column; // 1-based
};

// Identifiers, numbers and single punctuation characters; comments and preprocessor lines
// are skipped.
std::vector<GlslToken> tokenise(const std::string& text, int firstLine) {
    std::vector<GlslToken> out;
    int line = firstLine, column = 1;
    bool lineStart = true;
    std::size_t i = 0;
    const auto advance = [&](std::size_t n) {
        for (std::size_t k = 0; k < n && i < text.size(); ++k, ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
                lineStart = true;
            } else {
                ++column;
            }
        }
    };
    while (i < text.size()) {
        const char c = text[i];
        if (c == '\n' || std::isspace(static_cast<unsigned char>(c))) {
            advance(1);
        } else if (c == '#' && lineStart) {
            while (i < text.size() && text[i] != '\n') {
                advance(1);
            }
        } else if (text.compare(i, 2, "//") == 0) {
            while (i < text.size() && text[i] != '\n') {
                advance(1);
            }
        } else if (text.compare(i, 2, "/*") == 0) {
            advance(2);
            while (i < text.size() && text.compare(i, 2, "*/") != 0) {
                advance(1);
            }
            advance(2);
        } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') {
            lineStart = false;
            GlslToken t{{}, line, column};
            while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) ||
                                       text[i] == '_' || text[i] == '.')) {
                t.text += text[i];
                advance(1);
            }
            out.push_back(std::move(t));
        } else {
            lineStart = false;
            out.push_back({std::string(1, c), line, column});
            advance(1);
        }
    }
    return out;
}

bool isIdentifier(const std::string& s) {
    return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') &&
           s.find('.') == std::string::npos;
}

// The parameter types between '(' at `open` and its ')', one entry per parameter, qualifiers
// (in, const, highp...) dropped; `close` receives the index of the ')'.
std::vector<std::string> parameterTypes(const std::vector<GlslToken>& t, std::size_t open,
                                        std::size_t& close) {
    std::vector<std::string> types;
    std::vector<std::string> current;
    int depth = 0;
    std::size_t k = open;
    for (; k < t.size(); ++k) {
        const std::string& s = t[k].text;
        if (s == "(") {
            ++depth;
            continue;
        }
        if (s == ")" && --depth == 0) {
            break;
        }
        if (depth == 1 && s == ",") {
            types.push_back(current.empty() ? "" : current.front());
            current.clear();
        } else if (depth == 1 && s != "in" && s != "const" && s != "highp" && s != "mediump" &&
                   s != "lowp") {
            current.push_back(s);
        }
    }
    if (!current.empty()) {
        types.push_back(current.front());
    }
    if (types.size() == 1 && types[0] == "void") {
        types.clear();
    }
    close = k;
    return types;
}

struct Signature {
    std::string_view name;
    std::size_t arity;
    std::string_view written;
};
constexpr Signature entrySignatures[] = {
    {"BRDF", 5, "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)"},
    {"lighting", 5, "vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)"},
    {"ambient", 2, "vec3 ambient(vec3 V, vec3 N)"},
};

void checkSignature(const ModelFile& file, const GlslToken& returnType, const GlslToken& name,
                    const std::vector<std::string>& types) {
    for (const Signature& s : entrySignatures) {
        if (name.text != s.name) {
            continue;
        }
        bool right = returnType.text == "vec3" && types.size() == s.arity;
        for (const std::string& type : types) {
            right = right && type == "vec3";
        }
        if (!right) {
            throw ModelFileError(file.fileName, name.line, name.column,
                                 std::string(s.name) + "() is called as " + std::string(s.written) +
                                     "; define it so");
        }
    }
}

// Every function defined at the top level of `t` (not prototypes), in order; `check` sees
// each definition's return type, name and parameter types first.
template <typename Check>
std::vector<ModelFunction> definitions(const std::vector<GlslToken>& t, Check check) {
    std::vector<ModelFunction> out;
    int braces = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
        const std::string& s = t[k].text;
        if (s == "{") {
            ++braces;
        } else if (s == "}") {
            --braces;
        } else if (braces == 0 && k + 2 < t.size() && t[k + 2].text == "(" && isIdentifier(s) &&
                   isIdentifier(t[k + 1].text)) {
            std::size_t close = 0;
            const std::vector<std::string> types = parameterTypes(t, k + 2, close);
            if (close + 1 < t.size() && t[close + 1].text == "{") {
                check(t[k], t[k + 1], types);
                out.push_back({t[k + 1].text, t[k + 1].line, t[k + 1].column});
            }
            k = close; // past a prototype or a call in a global initialiser too
        }
    }
    return out;
}

} // namespace

std::vector<ModelFunction> glslFunctionDefinitions(const std::string& glsl) {
    return definitions(tokenise(glsl, 1), [](const auto&, const auto&, const auto&) {});
}

void readShaderFunctions(ModelFile& file, int beginLine) {
    file.functions = definitions(tokenise(file.shader, beginLine + 1),
                                 [&](const GlslToken& returnType, const GlslToken& name,
                                     const std::vector<std::string>& types) {
                                     checkSignature(file, returnType, name, types);
                                 });
    const ModelFunction* brdf = nullptr;
    const ModelFunction* lighting = nullptr;
    for (const ModelFunction& f : file.functions) {
        const bool isBrdf = f.name == "BRDF", isLighting = f.name == "lighting";
        const ModelFunction*& slot = isBrdf ? brdf : lighting;
        if (!isBrdf && !isLighting) {
            file.hasAmbient = file.hasAmbient || f.name == "ambient";
            continue;
        }
        if (slot != nullptr) {
            throw ModelFileError(file.fileName, f.line, f.column,
                                 f.name + "() is defined twice (first on line " +
                                     std::to_string(slot->line) + "); keep one");
        }
        slot = &f;
    }
    if (brdf != nullptr && lighting != nullptr) {
        const ModelFunction& second = brdf->line > lighting->line ? *brdf : *lighting;
        throw ModelFileError(file.fileName, second.line, second.column,
                             "the shader defines both BRDF() and lighting(); keep one: BRDF() "
                             "returns f, lighting() returns c(L) = pi f (N.L)+");
    }
    if (brdf == nullptr && lighting == nullptr) {
        throw ModelFileError(file.fileName, beginLine, 1,
                             "the shader defines neither BRDF() nor lighting(); define vec3 "
                             "BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) or vec3 lighting(vec3 "
                             "L, vec3 V, vec3 N, vec3 X, vec3 Y)");
    }
    file.form = brdf != nullptr ? ModelForm::Brdf : ModelForm::Lighting;
}

} // namespace shadelab::lighting
