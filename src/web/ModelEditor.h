// SPDX-License-Identifier: MIT
#pragma once
// The page's model editor (docs/web.md, "The model editor"): a .brdf source compiled onto
// every object of the scene as --model PATH.brdf is, its parameters as controls, and "Check
// against MODEL", `shadelab grade` run in the page on the last file that compiled.
//
// The editor's files lie in the memory file system: /editor/NAME as typed, /editor/good/NAME
// the last that compiled (what a check grades), and a check's failing pictures under /grade/.

#include <string>

#include <nlohmann/json.hpp>

#include "web/WebSession.h"

namespace shadelab::web {

WebSession& currentSession(); // the page's one session (WebApi.cpp)

// {"file", "parameters": [...]} once `text` compiled and draws every object; else
// {"errors": [{"line", "column", "message"}]}, the file's own line, with the last good program
// kept. A GLSL ES error on a line with an integer literal where desktop GLSL would have made
// it a float names the fix (docs/web.md, "BRDF Explorer's files").
nlohmann::json compileModel(WebSession& session, const std::string& name, const std::string& text);
// {"NAME": number or [r, g, b]...}: the editor's controls; the parameters, or {"error"}.
nlohmann::json setModelValues(WebSession& session, const nlohmann::json& values);
// Each of the editor's file's parameters: name, type, min, max, default, value, line.
nlohmann::json modelParameters(const WebSession& session);
// The grade of the last good file against the built-in `model`, on the probes named in
// `probes` (comma-separated; every probe when empty): --json's object, with "verdictLine",
// "caseLines" and, for each failing case, "pictures": {"case", "candidate", "reference",
// "difference"}, paths in the memory file system.
nlohmann::json checkModel(WebSession& session, const std::string& model, const std::string& probes);

// The message with the page's fix for desktop GLSL's implicit int-to-float conversions, when
// `line` (the file's line the message names) holds an integer literal and the message is a
// type mismatch; else the message itself.
std::string withIntegerLiteralFix(const std::string& message, const std::string& line);

} // namespace shadelab::web
