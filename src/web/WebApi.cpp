// SPDX-License-Identifier: MIT
// The functions the page calls (web/app.js, through emscripten's ccall). State travels as
// JSON text both ways; a returned string lives until the next call that returns one.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <emscripten/emscripten.h>
#include <nlohmann/json.hpp>

#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"
#include "scene/loader/AssetReader.h"
#include "web/Describe.h"
#include "web/ModelEditor.h"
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

// An error, and the built-in images a scene waits for where that is why ("needs": the page
// fetches them and asks again, docs/web.md).
const char* errorReply(const std::string& message) {
    json answer{{"error", message}};
    if (session()) {
        if (const std::vector<std::string> needed = session()->takeNeeded(); !needed.empty()) {
            answer["needs"] = needed;
        }
    }
    return reply(answer.dump());
}

} // namespace

namespace shadelab::web {
WebSession& currentSession() {
    return *session();
}
} // namespace shadelab::web

extern "C" {

// Makes the WebGL2 context on #canvas at WxH and loads `scene` (the URL's, so the first
// picture loads one scene only), else four-spheres; "" or the error.
EMSCRIPTEN_KEEPALIVE const char* shadelab_start(int width, int height, const char* scene) {
    try {
        session() = std::make_unique<WebSession>(width, height, scene);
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

// A file the page wrote into the memory file system with the others the user gave (docs/web.md,
// The user's files): a scene file, or an OBJ or glTF model, which gets a default scene.
EMSCRIPTEN_KEEPALIVE const char* shadelab_open_path(const char* path) {
    const std::string file(path);
    const std::string extension = file.substr(std::min(file.size(), file.rfind('.') + 1));
    const bool model = extension == "obj" || extension == "gltf" || extension == "glb" ||
                       extension == "OBJ" || extension == "GLTF" || extension == "GLB";
    if (const auto failure = model ? session()->loadModel(file) : session()->load(file)) {
        return errorReply(*failure);
    }
    return shadelab_describe();
}

// Copies the built-in file `relative` (a path under scenes/, "textures/bricks.png") to
// `destination`: for a scene opened from disk without a file it names. 0: no such built-in.
EMSCRIPTEN_KEEPALIVE int shadelab_builtin_copy(const char* relative, const char* destination) {
    const std::vector<std::uint8_t>* bytes = nullptr;
    try {
        bytes = shadelab::scene::loader::embeddedAsset(relative);
    } catch (const shadelab::scene::loader::AssetNotFetched&) {
        return 0; // the page fetches the large images first (files.js)
    }
    if (bytes == nullptr) {
        return 0;
    }
    std::ofstream out(destination, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes->data()),
              static_cast<std::streamsize>(bytes->size()));
    return out ? 1 : 0;
}

// The scene as a self-contained format-1 file, like the viewer's Ctrl+S.
EMSCRIPTEN_KEEPALIVE const char* shadelab_scene_json() {
    WebSession& s = *session();
    return reply(shadelab::scene::sceneToJson(s.scene()));
}

EMSCRIPTEN_KEEPALIVE void shadelab_resize(int width, int height) {
    session()->resize(width, height);
}

// Draws a frame, at `scale` of the canvas's sides while moving (1 at rest); "" or the error
// (a shader that does not compile, say) in one line.
EMSCRIPTEN_KEEPALIVE const char* shadelab_frame(double dtSeconds, double scale) {
    try {
        session()->frame(dtSeconds, scale);
        return reply("");
    } catch (const std::exception& error) {
        return reply(error.what());
    }
}

// Draws a frame and returns its RGBA pixels, row 0 at the top (width * height * 4 bytes).
EMSCRIPTEN_KEEPALIVE const unsigned char* shadelab_pixels() {
    static shadelab::io::Image image;
    shadelab_frame(0.0, 1.0);
    image = session()->readBack();
    return image.bytes().data();
}

// The size the last frame was drawn at, as width * 65536 + height.
EMSCRIPTEN_KEEPALIVE int shadelab_drawn_size() {
    return session()->drawnWidth() * 65536 + session()->drawnHeight();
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
