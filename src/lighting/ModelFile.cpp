// SPDX-License-Identifier: MIT
// The sections and the parameters section of a .brdf file (docs/model-files.md, "The format").
// The shader section's functions are found by lighting/ModelFileShader.cpp.
#include "lighting/ModelFile.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

namespace shadelab::lighting {

// Implemented in lighting/ModelFileShader.cpp.
void readShaderFunctions(ModelFile& file, int beginLine);

namespace {

struct Token {
    std::string_view text;
    int column; // 1-based
};

// The line's tokens up to a comment: a `#` at the start of a token begins one.
std::vector<Token> tokensOf(std::string_view line) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) {
            ++i;
        }
        if (i >= line.size() || line[i] == '#') {
            break;
        }
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') {
            ++i;
        }
        out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return out;
}

std::string format(float value) {
    std::ostringstream s;
    s << value;
    return s.str();
}

class ParameterReader {
public:
    ParameterReader(ModelFile& file, int line) : file_(file), line_(line) {}

    void read(const std::vector<Token>& tokens) {
        const Token& type = tokens[0];
        if (type.text == "float") {
            expectCount(tokens, 5, "float NAME MIN MAX DEFAULT");
            ModelParameter p = named(tokens[1], ModelParameterType::Float);
            p.min = number(tokens[2]);
            p.max = number(tokens[3]);
            p.defaultValue = glm::vec3(number(tokens[4]));
            if (p.min > p.max) {
                fail(tokens[2], "the minimum " + format(p.min) + " is above the maximum " +
                                    format(p.max) + "; swap them");
            }
            inRange(tokens[4], p.defaultValue.x, p.min, p.max);
            file_.parameters.push_back(p);
        } else if (type.text == "bool") {
            expectCount(tokens, 3, "bool NAME DEFAULT");
            ModelParameter p = named(tokens[1], ModelParameterType::Bool);
            const float value = number(tokens[2]);
            if (value != 0.0f && value != 1.0f) {
                fail(tokens[2], "a bool's default is 0 or 1, not " + std::string(tokens[2].text));
            }
            p.defaultValue = glm::vec3(value);
            file_.parameters.push_back(p);
        } else if (type.text == "color") {
            expectCount(tokens, 5, "color NAME R G B");
            ModelParameter p = named(tokens[1], ModelParameterType::Colour);
            for (int c = 0; c < 3; ++c) {
                p.defaultValue[c] = number(tokens[2 + c]);
                inRange(tokens[2 + c], p.defaultValue[c], 0.0f, 1.0f);
            }
            file_.parameters.push_back(p);
        } else {
            fail(type, "unknown parameter type '" + std::string(type.text) +
                           "'; write float, bool or color");
        }
    }

private:
    [[noreturn]] void fail(const Token& at, const std::string& message) const {
        throw ModelFileError(file_.fileName, line_, at.column, message);
    }

    void expectCount(const std::vector<Token>& tokens, std::size_t count,
                     const std::string& form) const {
        if (tokens.size() < count) {
            const Token end{{}, tokens.back().column + static_cast<int>(tokens.back().text.size())};
            fail(end, "too few values: write " + form);
        }
        if (tokens.size() > count) {
            fail(tokens[count], "unexpected '" + std::string(tokens[count].text) + "': write " +
                                    form + " (a comment starts with #)");
        }
    }

    ModelParameter named(const Token& name, ModelParameterType type) const {
        if (const std::string problem = parameterNameProblem(name.text); !problem.empty()) {
            fail(name, "the parameter name '" + std::string(name.text) + "' " + problem +
                           "; choose another name");
        }
        if (const ModelParameter* earlier = file_.find(name.text)) {
            fail(name, "the parameter '" + std::string(name.text) + "' is declared twice (first " +
                           "on line " + std::to_string(earlier->line) + "); remove one");
        }
        ModelParameter p;
        p.name = std::string(name.text);
        p.type = type;
        p.line = line_;
        p.column = name.column;
        if (type != ModelParameterType::Float) {
            p.min = 0.0f;
            p.max = 1.0f;
        }
        return p;
    }

    float number(const Token& token) const {
        // from_chars takes neither a leading '+' nor, portably, ".5"; strtod takes both.
        const std::string text(token.text);
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || text.empty() || !std::isfinite(value)) {
            fail(token, "'" + text + "' is not a number");
        }
        return static_cast<float>(value);
    }

    void inRange(const Token& token, float value, float min, float max) const {
        if (value < min || value > max) {
            fail(token, "the default " + std::string(token.text) + " is outside [" + format(min) +
                            ", " + format(max) + "]; choose a default in the range");
        }
    }

    ModelFile& file_;
    int line_;
};

enum class Section { None, Parameters, Shader, Done };

} // namespace

ModelFileError::ModelFileError(const std::string& fileName, int line, int column,
                               const std::string& message)
    : std::runtime_error(fileName + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": " + message),
      line_(line), column_(column) {}

ModelFile parseModelFile(std::string_view text, const std::string& fileName) {
    ModelFile file;
    file.fileName = fileName;
    Section section = Section::None;
    bool analytic = false, sawParameters = false, sawShader = false;
    int beginLine = 0, lineNumber = 0;
    std::size_t pos = 0;
    while (pos <= text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNumber;
        const std::vector<Token> tokens = tokensOf(line);
        const bool directive = !tokens.empty() && tokens[0].text.starts_with("::");
        const auto fail = [&](int column, const std::string& message) {
            throw ModelFileError(fileName, lineNumber, column, message);
        };
        if (section == Section::Shader && !(directive && tokens[0].text == "::end")) {
            file.shader.append(line).append("\n");
            continue;
        }
        if (tokens.empty()) {
            continue;
        }
        if (!analytic) {
            if (tokens[0].text != "analytic") {
                fail(tokens[0].column, "a model file starts with the line 'analytic' (BRDF "
                                       "Explorer's analytic format); add it as the first line");
            }
            analytic = true;
            continue;
        }
        if (directive) {
            const std::string_view word = tokens[0].text;
            const std::string_view what = tokens.size() > 1 ? tokens[1].text : std::string_view();
            if (word == "::begin" && section != Section::None) {
                fail(tokens[0].column, "::begin inside the parameters section; close it first "
                                       "with ::end parameters");
            }
            if (word == "::begin" && (what == "parameters" || what == "shader")) {
                if ((what == "parameters" && sawParameters) || (what == "shader" && sawShader)) {
                    fail(tokens[1].column,
                         "a second " + std::string(what) + " section; a file has one of each");
                }
                section = what == "parameters" ? Section::Parameters : Section::Shader;
                (what == "parameters" ? sawParameters : sawShader) = true;
                beginLine = lineNumber;
                file.shaderFirstLine = what == "shader" ? lineNumber + 1 : file.shaderFirstLine;
                continue;
            }
            if (word == "::end" && section == Section::Parameters && what == "parameters") {
                section = Section::None;
                continue;
            }
            if (word == "::end" && section == Section::Shader && what == "shader") {
                section = Section::None;
                continue;
            }
            fail(tokens[0].column, "unexpected '" + std::string(line.substr(tokens[0].column - 1)) +
                                       "'; sections are ::begin parameters ... ::end parameters "
                                       "and ::begin shader ... ::end shader");
        }
        if (section == Section::Parameters) {
            ParameterReader(file, lineNumber).read(tokens);
            continue;
        }
        fail(tokens[0].column, "text outside a section; put parameters between ::begin "
                               "parameters and ::end parameters, GLSL between ::begin shader "
                               "and ::end shader, or start the line with #");
    }
    if (section != Section::None) {
        const std::string name = section == Section::Shader ? "shader" : "parameters";
        throw ModelFileError(fileName, beginLine, 1,
                             "the " + name + " section is never closed; add ::end " + name);
    }
    if (!analytic) {
        throw ModelFileError(fileName, 1, 1,
                             "the file is empty; a model file starts with the "
                             "line 'analytic'");
    }
    if (!sawShader) {
        throw ModelFileError(fileName, lineNumber > 1 ? lineNumber - 1 : 1, 1,
                             "no shader section; add ::begin shader, the GLSL that defines "
                             "BRDF() or lighting(), and ::end shader");
    }
    readShaderFunctions(file, file.shaderFirstLine - 1);
    return file;
}

std::shared_ptr<const ModelFile> loadModelFile(const std::filesystem::path& path,
                                               const std::string& fileName) {
    const std::string name = fileName.empty() ? path.string() : fileName;
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) {
        throw ModelFileError(name, 1, 1, "cannot read the model file: no such file");
    }
    if (std::filesystem::file_size(path, error) > maxModelFileBytes) {
        throw ModelFileError(name, 1, 1,
                             "the model file is over " + std::to_string(maxModelFileBytes >> 20) +
                                 " MiB");
    }
    std::ifstream in(path, std::ios::binary);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in && !in.eof()) {
        throw ModelFileError(name, 1, 1, "cannot read the model file");
    }
    ModelFile file = parseModelFile(text, name);
    file.path = std::filesystem::weakly_canonical(std::filesystem::absolute(path), error);
    if (error) {
        file.path = std::filesystem::absolute(path);
    }
    return std::make_shared<const ModelFile>(std::move(file));
}

bool isModelFileName(std::string_view model) {
    return model.ends_with(".brdf");
}

const ModelParameter* ModelFile::find(std::string_view name) const {
    const std::optional<std::size_t> i = indexOf(name);
    return i ? &parameters[*i] : nullptr;
}

std::optional<std::size_t> ModelFile::indexOf(std::string_view name) const {
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        if (parameters[i].name == name) {
            return i;
        }
    }
    return std::nullopt;
}

const ModelFunction& ModelFile::entry() const {
    const std::string_view name = form == ModelForm::Brdf ? "BRDF" : "lighting";
    for (const ModelFunction& f : functions) {
        if (f.name == name) {
            return f;
        }
    }
    throw std::logic_error("a parsed model file always defines its entry function");
}

std::vector<glm::vec3> ModelFile::defaults() const {
    std::vector<glm::vec3> out;
    out.reserve(parameters.size());
    for (const ModelParameter& p : parameters) {
        out.push_back(p.defaultValue);
    }
    return out;
}

} // namespace shadelab::lighting
