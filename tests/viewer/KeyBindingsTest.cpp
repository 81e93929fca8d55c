// Keys 1-8 are the registry's models in order; the letters do what docs/viewer.md says.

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
    EXPECT_TRUE(std::holds_alternative<Reload>(*commandForKey(GLFW_KEY_R)));
    EXPECT_TRUE(std::holds_alternative<Screenshot>(*commandForKey(GLFW_KEY_F12)));
    EXPECT_TRUE(std::holds_alternative<Quit>(*commandForKey(GLFW_KEY_ESCAPE)));
    EXPECT_TRUE(std::holds_alternative<ToggleFlashlight>(*commandForKey(GLFW_KEY_L)));
    EXPECT_TRUE(std::holds_alternative<ToggleSkyAnchor>(*commandForKey(GLFW_KEY_K)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_Z));
    EXPECT_TRUE(std::holds_alternative<ToggleCameraMode>(*commandForKey(GLFW_KEY_O)));
    EXPECT_TRUE(std::holds_alternative<ToggleLightMarkers>(*commandForKey(GLFW_KEY_M)));
    EXPECT_NE(keyHelp().find("M light markers"), std::string_view::npos) << "the panel says so";
    // Ctrl+S saves; with Ctrl held nothing else acts, so Ctrl+W does not also fly.
    EXPECT_TRUE(std::holds_alternative<SaveScene>(*commandForKey(GLFW_KEY_S, true)));
    EXPECT_TRUE(std::holds_alternative<HoldMove>(*commandForKey(GLFW_KEY_S, false)));
    EXPECT_FALSE(commandForKey(GLFW_KEY_W, true));
    EXPECT_TRUE(isControlKey(GLFW_KEY_LEFT_CONTROL));
}

} // namespace
} // namespace shadelab::viewer
