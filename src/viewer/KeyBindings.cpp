// SPDX-License-Identifier: MIT
#include "viewer/KeyBindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "lighting/Registry.h"

namespace shadelab::viewer {
namespace {

using Chords = std::vector<KeyChord>;
using Commands = std::vector<ViewerCommand>;

// "1 constant, 2 lambert, ...": the model keys' docs follow the registry.
std::string modelList() {
    std::string list;
    const auto models = lighting::models();
    for (std::size_t i = 0; i < models.size(); ++i) {
        list += (i ? ", " : "") + std::to_string(i + 1) + " " + std::string(models[i].name);
    }
    return list;
}

Binding modelKeys() {
    Binding b{.input = "1 – " + std::to_string(lighting::models().size()),
              .brief = "1-" + std::to_string(lighting::models().size()) + " model (preset)",
              .does =
                  "lighting model of every material, in `shadelab models` order: " + modelList() +
                  ". Each material takes the model's **preset** (its colour rd stays), so "
                  "every model looks like itself; switching to Strauss also sets the ambient "
                  "to its preset's 0.2, and switching away gives the scene's own back",
              .chords = {},
              .commands = {}};
    for (std::size_t i = 0; i < lighting::models().size() && i < 9; ++i) {
        b.chords.push_back({GLFW_KEY_1 + static_cast<int>(i)});
        b.commands.emplace_back(ChooseModel{static_cast<lighting::ModelId>(i)});
    }
    return b;
}

std::vector<Binding> makeBindings() {
    using lighting::Shading;
    std::vector<Binding> table{
        {"W / S", "WASD/QE move", "move forward / back along the view direction",
         Chords{{GLFW_KEY_W}, {GLFW_KEY_S}},
         Commands{HoldMove{Move::Forward}, HoldMove{Move::Back}}},
        {"A / D", "", "move left / right", Chords{{GLFW_KEY_A}, {GLFW_KEY_D}},
         Commands{HoldMove{Move::Left}, HoldMove{Move::Right}}},
        {"Q / E", "", "move down / up, along the camera's up vector",
         Chords{{GLFW_KEY_Q}, {GLFW_KEY_E}}, Commands{HoldMove{Move::Down}, HoldMove{Move::Up}}},
        {"drag (left or right button)",
         "drag to look",
         "fly: look around, yaw and pitch on the sphere of directions. Orbit: turn the eye round "
         "the target",
         {},
         {}},
        {"middle drag",
         "middle-drag pans",
         "pan: the scene follows the cursor (eye and target move together)",
         {},
         {}},
        {"scroll wheel",
         "scroll zooms",
         "fly: fovY, 2 degrees a notch, between 5 and 120 degrees. Orbit: move nearer (×0.9 a "
         "notch) or farther",
         {},
         {}},
        {"O", "O orbit/fly", "switch between the fly camera and the orbit camera",
         Chords{{GLFW_KEY_O}}, Commands{ToggleCameraMode{}}},
        modelKeys(),
        {"F / G / P", "F/G/P shading", "flat, Gouraud or Phong shading for every material",
         Chords{{GLFW_KEY_F}, {GLFW_KEY_G}, {GLFW_KEY_P}},
         Commands{ChooseShading{Shading::Flat}, ChooseShading{Shading::Gouraud},
                  ChooseShading{Shading::Phong}}},
        {"L", "L flashlight",
         "switch the camera's flashlight off and on; a scene without one gets one (a spot of 10 "
         "to 14 degrees at the eye, pointing where you look)",
         Chords{{GLFW_KEY_L}}, Commands{ToggleFlashlight{}}},
        {"I", "I sky light",
         "switch the environment light, the sky lighting the scene, on and off; a scene with a "
         "sky but without one gets one of intensity 1",
         Chords{{GLFW_KEY_I}}, Commands{ToggleEnvironmentLight{}}},
        {"K", "K pin the sky", "pin the sky: stop it following the camera (below)",
         Chords{{GLFW_KEY_K}}, Commands{ToggleSkyAnchor{}}},
        {"X", "X shadows",
         "shadow maps off and on, for the lights that cast them (see [Shadows](#shadows))",
         Chords{{GLFW_KEY_X}}, Commands{ToggleShadows{}}},
        {"N", "N maps",
         "materials' normal, specular, roughness, occlusion and emissive maps off and on, to see "
         "what they add (see [Maps](lighting.md#maps))",
         Chords{{GLFW_KEY_N}}, Commands{ToggleSurfaceMaps{}}},
        {"U", "U term",
         "the term view: all, ambient, diffuse, specular and emissive in turn, each part of the "
         "colour alone (see [Term views](lighting.md#term-views))",
         Chords{{GLFW_KEY_U}}, Commands{CycleTerm{}}},
        {"left click",
         "click selects",
         "select the object under the cursor (see [Mouse](#mouse)); on the background, select "
         "nothing",
         {},
         {}},
        {"right click",
         "right-click plants",
         "plant a tree on the surface under the cursor",
         {},
         {}},
        {"Delete", "Del deletes", "remove the selected object, and every object it carries",
         Chords{{GLFW_KEY_DELETE}}, Commands{DeleteSelected{}}},
        {"B", "B curve", "show or hide the selected object's Bézier curve and control polygon",
         Chords{{GLFW_KEY_B}}, Commands{ToggleCurves{}}},
        {"M", "M light markers: drag one to move its light",
         "show or hide a marker at each point and spot light (see [Lights](#lights))",
         Chords{{GLFW_KEY_M}}, Commands{ToggleLightMarkers{}}},
        {"left drag on a marker",
         "",
         "move that light, keeping it under the cursor (markers shown)",
         {},
         {}},
        {"T", "T/R/S move, turn, scale the selection",
         "show the object gizmo's move handles on the selected object (see [The object "
         "gizmo](#the-object-gizmo)); T again hides them",
         Chords{{GLFW_KEY_T}}, Commands{ChooseGizmo{GizmoMode::Translate}}},
        {"R / S with an object selected", "",
         "the gizmo's rotate or scale handles, whether or not T came first; the key of the "
         "handles shown hides them. With nothing selected, S flies back and R does nothing",
         Chords{{.key = GLFW_KEY_R, .selection = true}, {.key = GLFW_KEY_S, .selection = true}},
         Commands{ChooseGizmo{GizmoMode::Rotate}, ChooseGizmo{GizmoMode::Scale}}},
        {"Esc with the gizmo shown", "", "hide the gizmo (without it, Esc quits)",
         Chords{{.key = GLFW_KEY_ESCAPE, .gizmo = true}}, Commands{ChooseGizmo{GizmoMode::Hidden}}},
        {"left drag on a handle",
         "",
         "arrow: move along its axis; square: move in its plane; ring: turn about its axis; box: "
         "scale along its axis. Hold Shift to snap: 0.25 units, 15 degrees, a factor of 0.1",
         {},
         {}},
        {"Ctrl+Z", "Ctrl+Z undo",
         "undo the last edit: a plant, a delete, a light or object moved, a material or light "
         "parameter, a model or shading change (the last 100; see [Undo and redo](#undo-and-redo))",
         Chords{{GLFW_KEY_Z, true}}, Commands{Undo{}}},
        {"Ctrl+Shift+Z / Ctrl+Y", "Ctrl+Shift+Z redo",
         "redo what Ctrl+Z undid; a new edit drops what is left to redo",
         Chords{{GLFW_KEY_Z, true, true}, {GLFW_KEY_Y, true}}, Commands{Redo{}, Redo{}}},
        {"Tab", "Tab next scene",
         "the next built-in scene (wrapping round); its own camera comes "
         "with it",
         Chords{{GLFW_KEY_TAB}}, Commands{NextScene{}}},
        {"F5 / Ctrl+R", "F5 reload",
         "reload the scene file and the shaders from disk (below); with edits not saved, it "
         "asks first: press it again to discard them",
         Chords{{GLFW_KEY_F5}, {GLFW_KEY_R, true}}, Commands{Reload{}, Reload{}}},
        {"F12", "F12 screenshot",
         "save a screenshot PNG (`--screenshot`, else `SCENE-view-001.png`, `-002`, ...)",
         Chords{{GLFW_KEY_F12}}, Commands{Screenshot{}}},
        {"Ctrl+S", "Ctrl+S save scene", "save the scene as a scene file (below)",
         Chords{{GLFW_KEY_S, true}}, Commands{SaveScene{}}},
        {"H", "H panel (its arrow folds it)",
         "hide or show the panel; its title bar's arrow folds it, its edges and corner resize it, "
         "and the Display section's text size scales its text",
         Chords{{GLFW_KEY_H}}, Commands{TogglePanel{}}},
        {"Esc", "Esc quit", "quit", Chords{{GLFW_KEY_ESCAPE}}, Commands{Quit{}}},
    };
    return table;
}

} // namespace

const std::vector<Binding>& bindings() {
    static const std::vector<Binding> table = makeBindings();
    return table;
}

bool isControlKey(int key) {
    return key == GLFW_KEY_LEFT_CONTROL || key == GLFW_KEY_RIGHT_CONTROL;
}

bool isShiftKey(int key) {
    return key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT;
}

std::optional<ViewerCommand> commandForKey(int key, bool control, bool shift, bool gizmo,
                                           bool selection) {
    const auto find = [&](const auto& accepts) -> std::optional<ViewerCommand> {
        for (const Binding& binding : bindings()) {
            for (std::size_t i = 0; i < binding.chords.size(); ++i) {
                const KeyChord& chord = binding.chords[i];
                // An exact match on Ctrl: with Ctrl held only the Ctrl chords mean anything,
                // so Ctrl+W must not also fly forward.
                if (chord.key == key && chord.control == control && accepts(chord)) {
                    return binding.commands[i];
                }
            }
        }
        return std::nullopt;
    };
    if (gizmo) {
        if (auto command = find([](const KeyChord& c) { return c.gizmo; })) {
            return command;
        }
    }
    if (selection) {
        if (auto command = find([](const KeyChord& c) { return c.selection; })) {
            return command;
        }
    }
    const auto plain = [](const KeyChord& c) { return !c.gizmo && !c.selection; };
    if (auto command = find([&](const KeyChord& c) { return plain(c) && c.shift == shift; })) {
        return command;
    }
    // Shift held for snapping does not stop W from flying.
    return find([&](const KeyChord& c) { return plain(c) && !c.shift; });
}

const std::string& keyHelp() {
    static const std::string help = [] {
        std::string line;
        for (const Binding& binding : bindings()) {
            if (!binding.brief.empty()) {
                line += (line.empty() ? "" : ", ") + binding.brief;
            }
        }
        return line;
    }();
    return help;
}

namespace {

// A "does" cell without its Markdown: **bold**, `code` and [text](#link) become plain text.
std::string plainText(const std::string& markdown) {
    std::string text;
    for (std::size_t i = 0; i < markdown.size(); ++i) {
        const char c = markdown[i];
        if (c == '*' || c == '`' || c == '[') {
            continue;
        }
        if (c == ']' && i + 1 < markdown.size() && markdown[i + 1] == '(') {
            i = markdown.find(')', i);
            if (i == std::string::npos) {
                break;
            }
            continue;
        }
        text += c;
    }
    return text;
}

// The columns a UTF-8 string takes: its bytes less the continuation bytes ("1 – 8", "×0.9").
std::size_t columnsOf(const std::string& text) {
    std::size_t columns = 0;
    for (const char c : text) {
        columns += (static_cast<unsigned char>(c) & 0xC0) == 0x80 ? 0 : 1;
    }
    return columns;
}

// `words` wrapped at `width` columns, each line after the first indented by `indent`.
std::string wrapped(const std::string& words, std::size_t indent, std::size_t width) {
    std::string out, line;
    std::size_t start = 0;
    while (start < words.size()) {
        std::size_t end = words.find(' ', start);
        if (end == std::string::npos) {
            end = words.size();
        }
        const std::string word = words.substr(start, end - start);
        if (!line.empty() && indent + columnsOf(line) + 1 + columnsOf(word) > width) {
            out += line + "\n" + std::string(indent, ' ');
            line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
        start = end + 1;
    }
    return out + line + "\n";
}

} // namespace

std::string keyTableText() {
    constexpr std::size_t column = 24, width = 100;
    std::string text;
    for (const Binding& binding : bindings()) {
        std::string input = "  " + binding.input;
        const std::size_t used = columnsOf(input);
        input +=
            used + 1 < column ? std::string(column - used, ' ') : "\n" + std::string(column, ' ');
        text += input + wrapped(plainText(binding.does), column, width);
    }
    return text;
}

std::string keyTableMarkdown() {
    std::string table = "| input | does |\n| --- | --- |\n";
    for (const Binding& binding : bindings()) {
        table += "| " + binding.input + " | " + binding.does + " |\n";
    }
    return table;
}

} // namespace shadelab::viewer
