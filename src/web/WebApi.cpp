// SPDX-License-Identifier: MIT
// The functions the page calls (web/app.js, through emscripten's ccall). State travels as
// JSON text both ways; a returned string lives until the next call that returns one.

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include <emscripten/emscripten.h>
#include <nlohmann/json.hpp>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"
#include "web/Describe.h"
#include "web/WebSession.h"

using nlohmann::json;
using shadelab::web::WebSession;

namespace {

std::unique_ptr<WebSession>& session() {
    static std::unique_ptr<WebSession> instance;
    return instance;
}

const char* reply(std::string text) {
    static std::string last;
    last = std::move(text);
    return last.c_str();
}

const char* errorReply(const std::string& message) {
    return reply(json{{"error", message}}.dump());
}

} // namespace

extern "C" {

// Makes the WebGL2 context on #canvas at WxH and loads four-spheres; "" or the error.
EMSCRIPTEN_KEEPALIVE const char* shadelab_start(int width, int height) {
    try {
        session() = std::make_unique<WebSession>(width, height);
        return reply("");
    } catch (const std::exception& error) {
        return reply(error.what());
    }
}

// Everything the page builds its controls from, and the current state (web/Describe.cpp).
EMSCRIPTEN_KEEPALIVE const char* shadelab_describe() {
    return reply(shadelab::web::describe(*session()).dump());
}

// Applies a JSON object of choices (Describe.h lists the keys); returns describe() or
// {"error": ...} with the state unchanged.
EMSCRIPTEN_KEEPALIVE const char* shadelab_apply(const char* text) {
    try {
        shadelab::web::apply(*session(), json::parse(text));
        return shadelab_describe();
    } catch (const std::exception& error) {
        return errorReply(error.what());
    }
}

// A scene file the user chose: written to the memory file system under its own name, so the
// loader's message names it, then loaded. On an error the last good scene stays.
EMSCRIPTEN_KEEPALIVE const char* shadelab_open(const char* name, const char* text) {
    const std::string path = std::string("/") + name;
    {
        std::ofstream out(path, std::ios::binary);
        out << text;
    }
    if (const auto failure = session()->load(path)) {
        std::remove(path.c_str());
        return errorReply(*failure);
    }
    return shadelab_describe();
}

// The scene as a self-contained format-1 file, like the viewer's Ctrl+S.
EMSCRIPTEN_KEEPALIVE const char* shadelab_scene_json() {
    WebSession& s = *session();
    return reply(shadelab::scene::sceneToJson(s.scene()));
}

EMSCRIPTEN_KEEPALIVE void shadelab_resize(int width, int height) {
    session()->resize(width, height);
}

// Draws a frame; "" or the error (a shader that does not compile, say) in one line.
EMSCRIPTEN_KEEPALIVE const char* shadelab_frame(double dtSeconds) {
    try {
        session()->frame(dtSeconds);
        return reply("");
    } catch (const std::exception& error) {
        return reply(error.what());
    }
}

// Draws a frame and returns its RGBA pixels, row 0 at the top (width * height * 4 bytes).
EMSCRIPTEN_KEEPALIVE const unsigned char* shadelab_pixels() {
    static shadelab::io::Image image;
    shadelab_frame(0.0);
    image = session()->readBack();
    return image.bytes().data();
}

// The camera: drag (dx, dy), scroll (offset), pan (dx, dy), hold (move 0-5, 1/0), orbit.
EMSCRIPTEN_KEEPALIVE void shadelab_camera(int what, double a, double b) {
    auto& camera = session()->camera();
    switch (what) {
    case 0:
        camera.drag(a, b);
        break;
    case 1:
        camera.scroll(a);
        break;
    case 2:
        camera.pan(a, b);
        break;
    case 3:
        camera.setHeld(static_cast<shadelab::viewer::Move>(static_cast<int>(a)), b != 0.0);
        break;
    default:
        camera.setMode(camera.mode() == shadelab::viewer::CameraMode::Orbit
                           ? shadelab::viewer::CameraMode::Fly
                           : shadelab::viewer::CameraMode::Orbit);
    }
}

// What pixel (x, y), (0, 0) the top-left, shows: as one line of `shadelab pick`.
EMSCRIPTEN_KEEPALIVE const char* shadelab_pick(int x, int y) {
    try {
        return reply(shadelab::web::pickJson(*session(), x, y).dump());
    } catch (const std::exception& error) {
        return errorReply(error.what());
    }
}

} // extern "C"
