// SPDX-License-Identifier: MIT
#include "web/ModelEditor.h"

#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <vector>

#include "gl/Api.h"
#include "grade/GradeCandidate.h"
#include "grade/GradeFile.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"

namespace shadelab::web {
namespace {

using nlohmann::json;

const std::filesystem::path editorFolder = "/editor";
const std::filesystem::path goodFolder = "/editor/good";
const std::filesystem::path gradeFolder = "/grade";

// The name as a file of its own folder: no path, and a name even when none was given.
std::string fileNameOf(const std::string& name) {
    const std::string base = std::filesystem::path(name).filename().string();
    return base.empty() || base == "." || base == ".." ? std::string("model.brdf") : base;
}

void writeText(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out << text;
}

std::string lineOf(const std::string& text, int line) {
    std::istringstream in(text);
    std::string current;
    for (int n = 1; std::getline(in, current); ++n) {
        if (n == line) {
            return current;
        }
    }
    return {};
}

json vectorJson(const glm::vec3& v, lighting::ModelParameterType type) {
    return type == lighting::ModelParameterType::Colour ? json::array({v.r, v.g, v.b}) : json(v.x);
}

} // namespace

std::string withIntegerLiteralFix(const std::string& message, const std::string& line) {
    // What GLSL ES compilers say when an int meets a float: no overload of max(0, x), no
    // operator for 2 * v, no conversion in float x = 0.
    static const std::regex mismatch("no matching overload|wrong operand types|cannot convert|int",
                                     std::regex::icase);
    // An integer literal: digits not part of a name or a float (1.5, 1e3, 2u).
    static const std::regex literal(R"((^|[^\w.])(\d+)(?![\w.]))");
    std::smatch found;
    const std::string code = line.substr(0, line.find("//"));
    if (!std::regex_search(message, mismatch) || !std::regex_search(code, found, literal)) {
        return message;
    }
    const std::string number = found[2].str();
    return message + "; GLSL ES 3.00 turns no int into a float, as desktop GLSL does: write " +
           number + ".0 for " + number + " where a float is meant";
}

json modelParameters(const WebSession& session) {
    json out = json::array();
    const auto& file = session.choices().modelFile;
    if (!file) {
        return out;
    }
    const lighting::Material* drawn = nullptr;
    for (const scene::Object& object : session.scene().objects) {
        if (session.scene().materialOf(object).file == file) {
            drawn = &session.scene().materialOf(object);
            break;
        }
    }
    for (std::size_t i = 0; i < file->parameters.size(); ++i) {
        const lighting::ModelParameter& p = file->parameters[i];
        const glm::vec3 value = drawn ? lighting::modelFileValue(*drawn, i) : p.defaultValue;
        out.push_back({{"name", p.name},
                       {"type", std::string(lighting::typeName(p.type))},
                       {"min", p.min},
                       {"max", p.max},
                       {"default", vectorJson(p.defaultValue, p.type)},
                       {"value", vectorJson(value, p.type)},
                       {"line", p.line}});
    }
    return out;
}

json compileModel(WebSession& session, const std::string& name, const std::string& text) {
    const std::string fileName = fileNameOf(name);
    writeText(editorFolder / fileName, text);
    try {
        auto parsed =
            std::make_shared<lighting::ModelFile>(lighting::parseModelFile(text, fileName));
        parsed->path = goodFolder / fileName;
        session.useModelFile(parsed);
        writeText(goodFolder / fileName, text);
        return {{"file", fileName}, {"parameters", modelParameters(session)}};
    } catch (const lighting::ModelFileError& e) {
        return {{"errors",
                 json::array(
                     {{{"line", e.line()},
                       {"column", e.column()},
                       {"message", withIntegerLiteralFix(e.what(), lineOf(text, e.line()))}}})}};
    } catch (const std::exception& e) {
        return {{"errors", json::array({{{"line", 0}, {"column", 0}, {"message", e.what()}}})}};
    }
}

json setModelValues(WebSession& session, const json& values) {
    if (!values.is_object()) {
        return {{"error", "the values are an object, e.g. {\"h\": 40}"}};
    }
    for (const auto& [name, value] : values.items()) {
        glm::vec3 v(0.0f);
        if (value.is_array() && value.size() == 3) {
            v = {value[0].get<float>(), value[1].get<float>(), value[2].get<float>()};
        } else if (value.is_number() || value.is_boolean()) {
            v = glm::vec3(value.is_boolean() ? (value.get<bool>() ? 1.0f : 0.0f)
                                             : value.get<float>());
        }
        if (!session.setModelFileValue(name, v)) {
            return {{"error", name + ": no parameter of the file, or a value out of its range"}};
        }
    }
    return {{"parameters", modelParameters(session)}};
}

json checkModel(WebSession& session, const std::string& model, const std::string& probes) {
    const auto id = lighting::findModel(model);
    const auto& file = session.choices().modelFile;
    if (!id) {
        return {{"error", "no built-in model '" + model + "'"}};
    }
    if (!file) {
        return {{"error", "no model file compiled yet"}};
    }
    grade::GradeRequest request;
    request.against = *id;
    request.values.model = *id; // MODEL's defaults, as `shadelab grade` without --values
    request.pictures = gradeFolder;
    // Gouraud and Phong: the page's flat shading (faced meshes, no geometry stage) differs
    // from the CPU reference at the probes' 96 pixels by more than the bounds even for a right
    // file (docs/web.md, "The model editor").
    request.shadings = {lighting::Shading::Gouraud, lighting::Shading::Phong};
    for (const grade::Probe& p : grade::probes()) {
        if (probes.empty() ||
            ("," + probes + ",").find("," + std::string(p.name) + ",") != std::string::npos) {
            request.probes.push_back(&p);
        }
    }
    std::filesystem::remove_all(gradeFolder);
    // A renderer of its own, as each `shadelab grade` process has: the page's options (its
    // instancing) and its programs stay as they are.
    static render::Renderer grader;
    grade::FileResult result;
    try {
        const grade::Candidate candidate =
            grade::loadCandidate((goodFolder / file->fileName).string(), request);
        result = grade::gradeCandidate(grader, candidate, request, file->fileName);
    } catch (const std::exception& e) {
        result.file = file->fileName;
        result.verdict = grade::Verdict::Error;
        result.detail = e.what();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    json out = grade::toJson(result);
    out["verdictLine"] = grade::verdictLine(result);
    out["caseLines"] = json::array();
    out["pictures"] = json::array();
    for (const grade::CaseResult& c : result.cases) {
        out["caseLines"].push_back(grade::caseLine(c));
    }
    // gradeCandidate wrote each failing case as STEM.png, -reference.png, -difference.png.
    std::error_code error;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(gradeFolder, error)) {
        const std::string name = entry.path().filename().string();
        const std::string suffix = "-difference.png";
        if (name.size() <= suffix.size() ||
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
            continue;
        }
        const std::string stem = name.substr(0, name.size() - suffix.size());
        const std::filesystem::path folder = entry.path().parent_path();
        out["pictures"].push_back({{"case", stem},
                                   {"candidate", (folder / (stem + ".png")).string()},
                                   {"reference", (folder / (stem + "-reference.png")).string()},
                                   {"difference", entry.path().string()}});
    }
    return out;
}

} // namespace shadelab::web
