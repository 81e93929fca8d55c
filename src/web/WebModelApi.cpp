// SPDX-License-Identifier: MIT
// The model editor's functions (docs/web.md, "The model editor"), called by web/editor.js
// through emscripten's ccall. Replies are JSON text that lives until the next reply.

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <emscripten/emscripten.h>
#include <nlohmann/json.hpp>

#include "grade/ExerciseText.h"
#include "grade/GradeCandidate.h"
#include "grade/GradeFile.h"
#include "lighting/ModelFile.h"
#include "lighting/Registry.h"
#include "web/ModelEditor.h"
#include "web/WebSession.h"

using nlohmann::json;

namespace {

const char* reply(const json& value) {
    static std::string last;
    last = value.dump();
    return last.c_str();
}

} // namespace

extern "C" {

// Compiles `text` as the model file `name` and draws every object with it: {"parameters":
// [...]} on success, else {"errors": [{"line", "column", "message"}]} with the last good
// program kept.
EMSCRIPTEN_KEEPALIVE const char* shadelab_model_compile(const char* name, const char* text) {
    return reply(shadelab::web::compileModel(shadelab::web::currentSession(), name, text));
}

// One parameter of the editor's file: {"name": [r, g, b]} or {"name": x}; the parameters.
EMSCRIPTEN_KEEPALIVE const char* shadelab_model_set(const char* text) {
    return reply(shadelab::web::setModelValues(shadelab::web::currentSession(), json::parse(text)));
}

// Back to the scene's own models.
EMSCRIPTEN_KEEPALIVE void shadelab_model_clear() {
    shadelab::web::currentSession().useModelFile(nullptr);
}

// `shadelab exercise MODEL`'s starter file; "" for a name that is no model.
EMSCRIPTEN_KEEPALIVE const char* shadelab_model_starter(const char* model) {
    const auto id = shadelab::lighting::findModel(model);
    static std::string text;
    text = id ? shadelab::grade::exerciseStarter(*id) : std::string();
    return text.c_str();
}

// "Check against MODEL": `shadelab grade`'s probes (`probes`, comma-separated names, or all
// when empty) and verdict for the editor's last good file, with each failing case's pictures
// written under /grade/ (ModelEditor.h).
EMSCRIPTEN_KEEPALIVE const char* shadelab_model_check(const char* model, const char* probes) {
    return reply(shadelab::web::checkModel(shadelab::web::currentSession(), model, probes));
}

} // extern "C"
