// SPDX-License-Identifier: MIT
// shadelab pick [SCENE] --at X,Y [--at X,Y ...] [--size WxH] [--time T]
// SCENE_FORMAT.md's Picking: one JSON line per --at, from the pick pass's id attachment and
// depth buffer. Every pixel is checked before anything is drawn, and every line is composed
// before any is printed, so an error leaves no partial output.

#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/Commands.h"
#include "cli/Arguments.h"
#include "cli/SceneOptions.h"
#include "platform/HeadlessContext.h"
#include "render/PickPass.h"

namespace shadelab::app {

using cli::Arguments;
using cli::parseSceneRequest;
using cli::SceneRequest;
using cli::UsageError;
using cli::withSceneOptions;

namespace {

const char* pickHelp =
    "usage: shadelab pick [SCENE] --at X,Y [--at X,Y ...] [--size WxH] [--time T]\n"
    "\n"
    "Says which object is seen at each pixel of the rendered picture, and where.\n"
    "\n"
    "  SCENE          a scene file (.json) or a built-in scene name; default: four-spheres\n"
    "  --at X,Y       a pixel: (0, 0) is the top-left one; the pick is at its centre;\n"
    "                 repeat it for more pixels\n"
    "  --size WxH     the picture's size in pixels; default: the scene's \"size\"\n"
    "  --time T       seconds, for the scene's moving steps; default 0\n"
    "\n"
    "For each --at it prints one line of JSON:\n"
    "  {\"pixel\": [X, Y], \"object\": \"east\", \"index\": 0, \"position\": [x, y, z]}\n"
    "with \"object\": null for an object without a name, and\n"
    "  {\"pixel\": [X, Y], \"object\": null, \"index\": null}\n"
    "where only the sky or background is seen. On an error it prints one line and exits "
    "non-zero.\n";

struct Pixel {
    int x = 0, y = 0;
};

std::optional<int> wholeNumber(const std::string& text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

Pixel parsePixel(const std::string& text) {
    const std::size_t comma = text.find(',');
    const std::optional<int> x =
        comma == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, comma));
    const std::optional<int> y =
        comma == std::string::npos ? std::nullopt : wholeNumber(text.substr(comma + 1));
    if (!x || !y) {
        throw UsageError("pick: --at '" + text +
                         "' is not a pixel X,Y of two whole numbers; write e.g. --at 640,360");
    }
    return {*x, *y};
}

void checkInside(const Pixel& p, scene::ImageSize size) {
    if (p.x < 0 || p.y < 0 || p.x >= size.width || p.y >= size.height) {
        throw UsageError("pick: --at " + std::to_string(p.x) + "," + std::to_string(p.y) +
                         " is outside the " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + " picture; X must be 0 to " +
                         std::to_string(size.width - 1) + " and Y 0 to " +
                         std::to_string(size.height - 1));
    }
}

// A JSON string literal.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(c));
            out += escape;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

// The shortest text that reads back as the same float.
std::string number(float value) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("0");
}

std::string pickLine(const Pixel& p, const std::optional<render::PickHit>& hit,
                     const scene::Scene& scene) {
    std::string line =
        "{\"pixel\": [" + std::to_string(p.x) + ", " + std::to_string(p.y) + "], \"object\": ";
    if (!hit) {
        return line + "null, \"index\": null}";
    }
    const std::string& name = scene.objects[static_cast<std::size_t>(hit->index)].name;
    line += name.empty() ? "null" : quoted(name);
    line += ", \"index\": " + std::to_string(hit->index) + ", \"position\": [" +
            number(hit->position.x) + ", " + number(hit->position.y) + ", " +
            number(hit->position.z) + "]}";
    return line;
}

} // namespace

int pickCommand(const Args& args) {
    const Arguments parsed("pick", args, {{"--at", ""}, {"--size", ""}, {"--time", ""}}, 1);
    if (parsed.wantsHelp()) {
        std::fputs(pickHelp, stdout);
        return 0;
    }
    std::vector<Pixel> pixels;
    for (const std::string& text : parsed.values("--at")) {
        pixels.push_back(parsePixel(text));
    }
    if (pixels.empty()) {
        throw UsageError("pick: give at least one pixel, e.g. --at 640,360");
    }
    SceneRequest request = parseSceneRequest(parsed);
    for (const Pixel& p : pixels) {
        checkInside(p, request.size);
    }

    platform::HeadlessContext context;
    render::PickPass pass;
    pass.draw(request.scene,
              scene::frameOf(request.scene, request.size.aspectRatio(), request.timeSeconds),
              request.size);
    std::string out;
    for (const Pixel& p : pixels) {
        out += pickLine(p, pass.at(p.x, p.y), request.scene) + "\n";
    }
    std::fputs(out.c_str(), stdout);
    return 0;
}

} // namespace shadelab::app
