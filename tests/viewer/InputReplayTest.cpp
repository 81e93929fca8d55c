// SPDX-License-Identifier: MIT
// The --input format: what each line means, and errors that name FILE:LINE.

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "viewer/InputReplay.h"

namespace shadelab::viewer {
namespace {

TEST(InputReplay, ParsesEveryEventKind) {
    const InputReplay replay = InputReplay::parse("# a comment line\n"
                                                  "0 key W down\n"
                                                  "\n"
                                                  "10 key w up   # names ignore case\n"
                                                  "10 mouse down\n"
                                                  "11 mouse move 120.5 96\n"
                                                  "12 mouse up right\n"
                                                  "13 scroll -2\n"
                                                  "14 resize 320 160\n"
                                                  "15 key F12 down\n"
                                                  "15 key TAB down\n",
                                                  "test.input");
    const auto& e = replay.events();
    ASSERT_EQ(e.size(), 9u);
    EXPECT_EQ(e[0].frame, 0);
    EXPECT_EQ(e[0].event.kind, InputKind::Key);
    EXPECT_EQ(e[0].event.key, GLFW_KEY_W);
    EXPECT_TRUE(e[0].event.pressed);
    EXPECT_FALSE(e[1].event.pressed);
    EXPECT_EQ(e[2].event.kind, InputKind::MouseButton);
    EXPECT_EQ(e[2].event.button, GLFW_MOUSE_BUTTON_LEFT);
    EXPECT_EQ(e[3].event.kind, InputKind::CursorMove);
    EXPECT_DOUBLE_EQ(e[3].event.x, 120.5);
    EXPECT_DOUBLE_EQ(e[3].event.y, 96.0);
    EXPECT_EQ(e[4].event.button, GLFW_MOUSE_BUTTON_RIGHT);
    EXPECT_FALSE(e[4].event.pressed);
    EXPECT_EQ(e[5].event.kind, InputKind::Scroll);
    EXPECT_DOUBLE_EQ(e[5].event.y, -2.0);
    EXPECT_EQ(e[6].event.kind, InputKind::Resize);
    EXPECT_DOUBLE_EQ(e[6].event.x, 320.0);
    EXPECT_EQ(e[7].event.key, GLFW_KEY_F12);
    EXPECT_EQ(e[8].event.key, GLFW_KEY_TAB);
    EXPECT_EQ(replay.lastFrame(), 15);
}

TEST(InputReplay, TakesEachEventOnceAtItsFrame) {
    InputReplay replay = InputReplay::parse("2 key W down\n2 key A down\n5 key W up\n", "t");
    EXPECT_TRUE(replay.take(1).empty());
    EXPECT_EQ(replay.take(2).size(), 2u);
    EXPECT_TRUE(replay.take(2).empty()) << "an event is delivered once";
    EXPECT_EQ(replay.take(9).size(), 1u) << "a late frame gets everything due by then";
}

void expectError(const std::string& text, const std::string& expected) {
    try {
        (void)InputReplay::parse(text, "moves.txt");
        ADD_FAILURE() << "no error for: " << text;
    } catch (const ReplayError& e) {
        EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
            << "message: " << e.what() << "\nexpected to contain: " << expected;
    }
}

TEST(InputReplay, ErrorsNameTheFileAndLine) {
    expectError("0 key W down\n\n1 key WW down\n", "moves.txt:3: unknown key 'WW'");
    expectError("x key W down\n", "moves.txt:1: FRAME 'x' is not a whole number");
    expectError("-1 key W down\n", "moves.txt:1: FRAME '-1'");
    expectError("0 key W sideways\n", "moves.txt:1: 'sideways' should be 'down' or 'up'");
    expectError("0 key W\n", "moves.txt:1: expected 'FRAME key NAME down|up'");
    expectError("5 key W down\n4 key W up\n", "moves.txt:2: frame 4 comes after frame 5");
    expectError("0 jump\n", "moves.txt:1: unknown event 'jump'");
    expectError("0 mouse move 1\n", "moves.txt:1: expected 'FRAME mouse move X Y'");
    expectError("0 mouse down thumb\n", "unknown mouse button 'thumb'");
    expectError("0 scroll up\n", "moves.txt:1: DY 'up' is not a number");
    expectError("0 resize 0 10\n", "WIDTH '0' is not a whole number >= 1");
    expectError("7\n", "moves.txt:1: expected 'FRAME EVENT ...'");
}

TEST(InputReplay, AMissingFileIsNamed) {
    try {
        (void)InputReplay::load("/nonexistent/replay.txt");
        FAIL();
    } catch (const ReplayError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/replay.txt"), std::string::npos);
    }
}

} // namespace
} // namespace shadelab::viewer
