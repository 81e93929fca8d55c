// SPDX-License-Identifier: MIT
#pragma once
// Which key does what: one table of bindings, from which the key lookup, the panel's help line
// and docs/viewer.md's key table are all made (a test holds the page to the table), so the
// three cannot disagree.

#include <optional>
#include <string>
#include <vector>

#include "viewer/ViewerCommand.h"

namespace shadelab::viewer {

struct KeyChord {
    int key = 0;            // a GLFW key code
    bool control = false;   // with a Ctrl key held
    bool shift = false;     // with a Shift key held (a chord without it takes either)
    bool gizmo = false;     // only while the object gizmo is shown, where it comes first
    bool selection = false; // only while an object is selected, where it comes first
};

struct Binding {
    std::string input; // how the docs name it: "W / S", "Ctrl+S", "1 – 8", "left click"
    std::string brief; // its part of the panel's one-line help; empty: not there
    std::string does;  // docs/viewer.md's "does" cell
    // The keys bound, each to commands[i]; none for a mouse input, which the table documents
    // beside the keys but InputRouter produces.
    std::vector<KeyChord> chords;
    std::vector<ViewerCommand> commands;
};

// Every binding, in the order of the docs' table.
const std::vector<Binding>& bindings();

// The command bound to a GLFW key code, if any; `control` and `shift` say whether a Ctrl or
// a Shift key is held, `gizmo` whether the object gizmo is shown (then Esc hides it),
// `selection` whether an object is selected (then R and S choose the gizmo's handles). A
// HoldMove comes as a key-down; the router sets `held` from the key's state.
std::optional<ViewerCommand> commandForKey(int key, bool control = false, bool shift = false,
                                           bool gizmo = false, bool selection = false);
// Whether `key` is one of the Ctrl keys, which the router tracks for Ctrl+S.
bool isControlKey(int key);
// Whether `key` is one of the Shift keys (Ctrl+Shift+Z, and the gizmo's snapping).
bool isShiftKey(int key);

// One line for the panel, e.g. "WASD/QE move | drag look | ...".
const std::string& keyHelp();
// docs/viewer.md's "Keys and mouse" table, as Markdown.
std::string keyTableMarkdown();
// Every binding as plain text for `view --help`: the input, then what it does, wrapped.
std::string keyTableText();

} // namespace shadelab::viewer
