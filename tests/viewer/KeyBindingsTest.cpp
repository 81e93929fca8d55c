// SPDX-License-Identifier: MIT
// Keys 1-8 are the registry's models in order; the letters do what docs/viewer.md says, and
// the page's key table and the panel's help line are the bindings' own.

#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "lighting/Registry.h"
#include "viewer/KeyBindings.h"

namespace shadelab::viewer {
namespace {

TEST(KeyBindings, DigitsChooseTheModelsInRegistryOrder) {
    ASSERT_EQ(lighting::models().size(), 8u);
    for (int i = 0; i < 8; ++i) {
        const auto command = commandForKey(GLFW_KEY_1 + i);
        ASSERT_TRUE(command && std::holds_alternative<ChooseModel>(*command));
        EXPECT_EQ(std::get<ChooseModel>(*command).model, i);
    }
    EXPECT_FALSE(commandForKey(GLFW_KEY_9)) << "there is no ninth model";
}

TEST(KeyBindings, LettersAndSpecialKeys) {
    EXPECT_EQ(std::get<ChooseShading>(*commandForKey(GLFW_KEY_F)).shading, lighting::Shading::Flat);
    EXPECT_EQ(std::get<ChooseShading>(*commandForKey(GLFW_KEY_G)).shading,
              lighting::Shading::Gouraud);
    EXPECT_EQ(std::get<ChooseShading>(*commandForKey(GLFW_KEY_P)).shading,
              lighting::Shading::Phong);
    EXPECT_EQ(std::get<HoldMove>(*commandForKey(GLFW_KEY_W)).move, Move::Forward);
    EXPECT_EQ(std::get<HoldMove>(*commandForKey(GLFW_KEY_Q)).move, Move::Down);
    EXPECT_TRUE(std::holds_alternative<NextScene>(*commandForKey(GLFW_KEY_TAB)));
    // Reload discards edits, so it is on keys no one hits by mistake: F5 and Ctrl+R, never R.
    EXPECT_TRUE(std::holds_alternative<Reload>(*commandForKey(GLFW_KEY_F5)));
    EXPECT_TRUE(std::holds_alternative<Reload>(*commandForKey(GLFW_KEY_R, true)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_R));
    EXPECT_TRUE(std::holds_alternative<Screenshot>(*commandForKey(GLFW_KEY_F12)));
    EXPECT_TRUE(std::holds_alternative<Quit>(*commandForKey(GLFW_KEY_ESCAPE)));
    EXPECT_TRUE(std::holds_alternative<ToggleFlashlight>(*commandForKey(GLFW_KEY_L)));
    EXPECT_TRUE(std::holds_alternative<ToggleSkyAnchor>(*commandForKey(GLFW_KEY_K)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_Z));
    EXPECT_TRUE(std::holds_alternative<ToggleCameraMode>(*commandForKey(GLFW_KEY_O)));
    EXPECT_TRUE(std::holds_alternative<ToggleLightMarkers>(*commandForKey(GLFW_KEY_M)));
    EXPECT_TRUE(std::holds_alternative<ToggleShadows>(*commandForKey(GLFW_KEY_X)));
    EXPECT_TRUE(std::holds_alternative<ToggleSurfaceMaps>(*commandForKey(GLFW_KEY_N)));
    EXPECT_NE(keyHelp().find("M light markers"), std::string_view::npos) << "the panel says so";
    // Ctrl+S saves; with Ctrl held nothing else acts, so Ctrl+W does not also fly.
    EXPECT_TRUE(std::holds_alternative<SaveScene>(*commandForKey(GLFW_KEY_S, true)));
    EXPECT_TRUE(std::holds_alternative<HoldMove>(*commandForKey(GLFW_KEY_S, false)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_W, true));
    EXPECT_TRUE(isControlKey(GLFW_KEY_LEFT_CONTROL));
}

TEST(KeyBindings, EveryChordHasOneCommandAndNoKeyIsBoundTwice) {
    std::set<std::tuple<int, bool, bool, bool, bool>> seen;
    for (const Binding& binding : bindings()) {
        EXPECT_EQ(binding.chords.size(), binding.commands.size()) << binding.input;
        EXPECT_FALSE(binding.does.empty()) << binding.input;
        for (const KeyChord& chord : binding.chords) {
            EXPECT_TRUE(
                seen.insert({chord.key, chord.control, chord.shift, chord.gizmo, chord.selection})
                    .second)
                << binding.input << " binds a key another binding has";
        }
    }
}

TEST(KeyBindings, UndoRedoAndTheGizmosKeys) {
    EXPECT_TRUE(std::holds_alternative<Undo>(*commandForKey(GLFW_KEY_Z, true)));
    EXPECT_TRUE(std::holds_alternative<Redo>(*commandForKey(GLFW_KEY_Z, true, true)));
    EXPECT_TRUE(std::holds_alternative<Redo>(*commandForKey(GLFW_KEY_Y, true)));
    EXPECT_EQ(std::get<ChooseGizmo>(*commandForKey(GLFW_KEY_T)).mode, GizmoMode::Translate);
    // With an object selected, R and S pick the gizmo's handles, whether or not it is shown;
    // with it shown Esc hides it. With nothing selected S flies back, R does nothing and Esc
    // quits.
    for (const bool shown : {false, true}) {
        EXPECT_EQ(std::get<ChooseGizmo>(*commandForKey(GLFW_KEY_R, false, false, shown, true)).mode,
                  GizmoMode::Rotate);
        EXPECT_EQ(std::get<ChooseGizmo>(*commandForKey(GLFW_KEY_S, false, false, shown, true)).mode,
                  GizmoMode::Scale);
    }
    EXPECT_EQ(std::get<ChooseGizmo>(*commandForKey(GLFW_KEY_ESCAPE, false, false, true)).mode,
              GizmoMode::Hidden);
    EXPECT_TRUE(
        std::holds_alternative<Quit>(*commandForKey(GLFW_KEY_ESCAPE, false, false, false, true)));
    EXPECT_TRUE(std::holds_alternative<HoldMove>(*commandForKey(GLFW_KEY_S)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_R));
    EXPECT_TRUE(std::holds_alternative<Quit>(*commandForKey(GLFW_KEY_ESCAPE)));
    // W flies with the gizmo shown, and Shift (held to snap) stops nothing.
    EXPECT_TRUE(std::holds_alternative<HoldMove>(*commandForKey(GLFW_KEY_W, false, false, true)));
    EXPECT_TRUE(std::holds_alternative<HoldMove>(*commandForKey(GLFW_KEY_S, false, true)));
    EXPECT_TRUE(std::holds_alternative<SaveScene>(*commandForKey(GLFW_KEY_S, true, false, true)))
        << "Ctrl+S saves with the gizmo shown";
    EXPECT_TRUE(isShiftKey(GLFW_KEY_LEFT_SHIFT));
}

TEST(KeyBindings, TheHelpLineNamesEveryBindingThatHasABrief) {
    for (const Binding& binding : bindings()) {
        if (!binding.brief.empty()) {
            EXPECT_NE(keyHelp().find(binding.brief), std::string::npos) << binding.brief;
        }
    }
    EXPECT_NE(keyHelp().find("1-" + std::to_string(lighting::models().size())), std::string::npos)
        << "the model keys follow the registry";
}

TEST(KeyBindings, TheHelpTextNamesEveryBinding) {
    const std::string text = keyTableText();
    for (const Binding& binding : bindings()) {
        EXPECT_NE(text.find("  " + binding.input), std::string::npos) << binding.input;
    }
    EXPECT_EQ(text.find("]("), std::string::npos) << "no Markdown links in plain text:\n" << text;
    EXPECT_EQ(text.find("**"), std::string::npos) << text;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::size_t columns = 0; // UTF-8: the continuation bytes take no column
        for (const char c : line) {
            columns += (static_cast<unsigned char>(c) & 0xC0) == 0x80 ? 0 : 1;
        }
        EXPECT_LE(columns, 100u) << line;
    }
}

TEST(KeyBindings, DocsViewerMdHasTheBindingsOwnTable) {
    std::ifstream in(SHADELAB_VIEWER_DOC);
    ASSERT_TRUE(in) << SHADELAB_VIEWER_DOC;
    std::stringstream page;
    page << in.rdbuf();
    EXPECT_NE(page.str().find(keyTableMarkdown()), std::string::npos)
        << "docs/viewer.md's key table differs from viewer/KeyBindings.cpp; paste this there:\n"
        << keyTableMarkdown();
}

} // namespace
} // namespace shadelab::viewer
