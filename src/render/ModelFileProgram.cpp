// SPDX-License-Identifier: MIT
#include "render/ModelFileProgram.h"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "gl/Capabilities.h"

namespace shadelab::render {
namespace {

using lighting::ModelFile;
using lighting::ModelFileError;
using lighting::ModelParameter;
using lighting::ModelParameterType;

// The file unit's entry points, called by the adapters below; L, V, N, X, Y as the file's
// functions take them, then the material's rd and ra and the texel (docs/model-files.md).
constexpr const char* entryPrototypes =
    "vec3 shadelabFileLighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y, vec3 rd, vec3 ra,\n"
    "                          vec3 texel);\n"
    "vec3 shadelabFileAmbient(vec3 V, vec3 N, vec3 rd, vec3 ra, vec3 texel);\n";

// A parameter's uniform type: a colour is a vec3, the others are named as the file names them.
std::string glslType(ModelParameterType type) {
    return type == ModelParameterType::Colour ? "vec3" : std::string(lighting::typeName(type));
}

// Where the file's parameters and functions are named, to point a message at one of them.
struct FileName {
    std::string name;
    int line;
    int column;
    bool parameter;
};

std::vector<FileName> namesOf(const ModelFile& file) {
    std::vector<FileName> out;
    for (const ModelParameter& p : file.parameters) {
        out.push_back({p.name, p.line, p.column, true});
    }
    for (const lighting::ModelFunction& f : file.functions) {
        out.push_back({f.name, f.line, f.column, false});
    }
    return out;
}

} // namespace

std::string modelFileDefines() {
    // AMBIENT is called in shadeWith (shaders/lighting.glsl) where the frame f is in scope; a
    // file's ambient() reads V and N, which a built-in's ambient term does not.
    return "#define MODEL_FILE\n"
           "#define REFLECT shadelabFileReflect\n"
           "#define AMBIENT(m, Ia) ((Ia) * shadelabFileAmbient(f.V, f.N, (m).rd, (m).ra, "
           "shadelabTexelNow))\n"
           "#define MODEL_USES_LIGHTS 1\n";
}

std::string modelFileAdapterGlsl() {
    return std::string(entryPrototypes) +
           "// The texel of the fragment being shaded (shadeTextured), else 1.\n"
           "vec3 shadelabTexelNow = vec3(1.0);\n"
           "vec3 shadelabFileReflect(MaterialParams m, Frame f) {\n"
           // A file's c(L) is not split into diffuse and specular: a term view other than
           // `all` draws none of it (docs/model-files.md, "Term views").
           "#if defined(TERM_VIEW)\n"
           "    return vec3(0.0);\n"
           "#else\n"
           "    return shadelabFileLighting(f.L, f.V, f.N, f.T, f.B, m.rd, m.ra, "
           "shadelabTexelNow);\n"
           "#endif\n"
           "}\n";
}

std::string composeModelFileUnit(const ModelFile& file, const UnitNaming& naming) {
    std::string out(naming.inlined ? "" : gl::capabilities().glslHeader);
    bool hasRd = false, hasRa = false;
    for (const ModelParameter& p : file.parameters) {
        if (lighting::isTexturedColour(p)) {
            // Set from the material by the entry points, so that shadeAffine's rd = ra = 0
            // and shadeTextured's rd * texel reach the file's code.
            out += "vec3 " + p.name + ";\n";
            (p.name == "rd" ? hasRd : hasRa) = true;
        } else {
            out += "uniform " + glslType(p.type) + " " + p.name + ";\n";
        }
    }
    out += "vec3 shadelabTexel;\n";
    out += naming.fileLine.empty() ? "#line " + std::to_string(file.shaderFirstLine) + "\n"
                                   : naming.fileLine;
    out += naming.shader.empty() ? file.shader : naming.shader;
    // Past any line of the file, so an error here is told apart (compileModelFileUnit).
    out += naming.entryLine.empty() ? "#line " + std::to_string(gl::lineBlock + 1) + "\n"
                                    : naming.entryLine;
    std::string set = std::string(hasRd ? "    rd = shadelabRd;\n" : "") +
                      (hasRa ? "    ra = shadelabRa;\n" : "") +
                      "    shadelabTexel = shadelabTexelIn;\n";
    out += "vec3 shadelabFileLighting(vec3 shadelabL, vec3 shadelabV, vec3 shadelabN,\n"
           "                          vec3 shadelabX, vec3 shadelabY, vec3 shadelabRd,\n"
           "                          vec3 shadelabRa, vec3 shadelabTexelIn) {\n" +
           set;
    if (file.form == lighting::ModelForm::Brdf) {
        // c(L) = pi f (N.L)+ (docs/model-files.md); f is not asked for where N.L <= 0, so a
        // BRDF undefined there cannot put a NaN into the sum.
        out += "    float shadelabNdotL = dot(shadelabN, shadelabL);\n"
               "    if (shadelabNdotL <= 0.0) {\n"
               "        return vec3(0.0);\n"
               "    }\n"
               "    return 3.14159265358979323846 * shadelabNdotL *\n"
               "           " +
               naming.brdf +
               "(shadelabL, shadelabV, shadelabN, shadelabX, shadelabY);\n"
               "}\n";
    } else {
        out += "    return " + naming.lighting +
               "(shadelabL, shadelabV, shadelabN, shadelabX, shadelabY);\n}\n";
    }
    out += "vec3 shadelabFileAmbient(vec3 shadelabV, vec3 shadelabN, vec3 shadelabRd,\n"
           "                         vec3 shadelabRa, vec3 shadelabTexelIn) {\n" +
           set +
           (file.hasAmbient ? "    return " + naming.ambient + "(shadelabV, shadelabN);\n}\n"
                            : "    return vec3(0.0);\n}\n");
    return out;
}

void checkModelFileNames(const ModelFile& file, const std::vector<std::string>& stageTexts) {
    // shadelab's globals are uX (uniforms), vX and gX (between stages), aX (attributes) and
    // fragColor; its functions are found by the parser's own reading of GLSL.
    static const std::regex global(R"(\b(?:[uvga][A-Z]\w*|fragColor)\b)");
    std::set<std::string> globals, functions;
    for (const std::string& text : stageTexts) {
        for (auto it = std::sregex_iterator(text.begin(), text.end(), global);
             it != std::sregex_iterator(); ++it) {
            globals.insert(it->str());
        }
        for (const lighting::ModelFunction& f : lighting::glslFunctionDefinitions(text)) {
            functions.insert(f.name);
        }
    }
    for (const FileName& n : namesOf(file)) {
        if (globals.count(n.name) != 0 || functions.count(n.name) != 0) {
            throw ModelFileError(file.fileName, n.line, n.column,
                                 std::string(n.parameter ? "the parameter" : "the function") +
                                     " name '" + n.name +
                                     "' is one of shadelab's own GLSL names; rename it");
        }
    }
}

std::unique_ptr<gl::Shader> compileModelFileUnit(const ModelFile& file, GLenum stage) {
    try {
        return std::make_unique<gl::Shader>(stage, composeModelFileUnit(file),
                                            std::vector<std::string>{file.fileName});
    } catch (const gl::ShaderError& e) {
        // Mesa: "0:LINE(COLUMN): error: message"; others "0(LINE) : error C0000: message";
        // ANGLE, the browsers' (the page): "ERROR: 0:LINE: message".
        static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*error:\s*(.*)$)");
        static const std::regex other(R"(^\s*\d+\((\d+)\)\s*:\s*error\s*\w*:\s*(.*)$)");
        static const std::regex angle(R"(^\s*ERROR:\s*\d+:(\d+):\s*(.*)$)");
        std::istringstream lines(e.driverLog());
        std::string line;
        while (std::getline(lines, line)) {
            std::smatch m;
            int at = 0, column = 1;
            std::string message;
            if (std::regex_match(line, m, mesa)) {
                at = std::stoi(m[1]);
                column = std::stoi(m[2]);
                message = m[3];
            } else if (std::regex_match(line, m, other) || std::regex_match(line, m, angle)) {
                at = std::stoi(m[1]);
                message = m[2];
            } else {
                continue;
            }
            if (at > static_cast<int>(gl::lineBlock)) {
                // In the entry points: the file's function cannot be called as written.
                const lighting::ModelFunction& entry = file.entry();
                throw ModelFileError(file.fileName, entry.line, entry.column,
                                     "shadelab cannot call " + entry.name + "(): " + message);
            }
            throw ModelFileError(file.fileName, at, std::max(column, 1), message);
        }
        const lighting::ModelFunction& entry = file.entry();
        throw ModelFileError(file.fileName, entry.line, entry.column, e.what());
    }
}

void throwModelFileLinkError(const ModelFile& file, const gl::ShaderError& error) {
    const std::string& log =
        error.driverLog().empty() ? std::string(error.what()) : error.driverLog();
    std::string oneLine = log;
    std::replace(oneLine.begin(), oneLine.end(), '\n', ' ');
    while (!oneLine.empty() && oneLine.back() == ' ') {
        oneLine.pop_back();
    }
    for (const FileName& n : namesOf(file)) {
        const std::regex word("[`'\"]" + n.name + "[`'\"(]");
        if (std::regex_search(log, word)) {
            throw ModelFileError(file.fileName, n.line, n.column, "link error: " + oneLine);
        }
    }
    const lighting::ModelFunction& entry = file.entry();
    throw ModelFileError(file.fileName, entry.line, entry.column, "link error: " + oneLine);
}

ModelFileUniforms::ModelFileUniforms(const gl::Program& program, const ModelFile& file) {
    for (std::size_t i = 0; i < file.parameters.size(); ++i) {
        const ModelParameter& p = file.parameters[i];
        if (lighting::isTexturedColour(p)) {
            continue; // through the material block's rd and ra
        }
        if (const GLint location = program.uniformLocation(p.name); location >= 0) {
            slots_.push_back({i, location, p.type});
        }
    }
}

std::size_t ModelFileUniforms::upload(const lighting::Material& material) const {
    for (const Slot& s : slots_) {
        const glm::vec3 value = lighting::modelFileValue(material, s.index);
        if (s.type == ModelParameterType::Colour) {
            gl::Program::set(s.location, value);
        } else if (s.type == ModelParameterType::Bool) {
            gl::Program::set(s.location, value.x != 0.0f ? 1 : 0);
        } else {
            gl::Program::set(s.location, value.x);
        }
    }
    return slots_.size();
}

} // namespace shadelab::render
