// SPDX-License-Identifier: MIT
// The panel's layout (viewer/PanelLayout.h): rows of buttons wrap instead of clipping a label
// (the Scenes section's "Save scene (Ctrl+S)" was cut at a 1024-pixel-wide window), and the
// panel's first size follows the window and the text scale.

#include <gtest/gtest.h>

#include "viewer/PanelLayout.h"

namespace shadelab::viewer {
namespace {

TEST(PanelLayout, ARowWrapsBeforeAButtonThatWouldNotFit) {
    // Three buttons of 80, 120 and 150 px with 8 px between them: 80 + 8 + 120 = 208 fits in
    // 300, and 208 + 8 + 150 = 366 does not, so the third starts the next row.
    EXPECT_EQ(wrapBefore({80.0f, 120.0f, 150.0f}, 300.0f, 8.0f),
              (std::vector<bool>{true, false, true}));
    EXPECT_EQ(wrapBefore({80.0f, 120.0f, 150.0f}, 366.0f, 8.0f),
              (std::vector<bool>{true, false, false}))
        << "exactly the width fits";
    // A button wider than the row still gets a row of its own, and the next one too.
    EXPECT_EQ(wrapBefore({400.0f, 50.0f}, 300.0f, 8.0f), (std::vector<bool>{true, true}));
    EXPECT_TRUE(wrapBefore({}, 300.0f, 8.0f).empty());
}

TEST(PanelLayout, TheFirstSizeFollowsTheWindowAndTheTextScale) {
    const PanelSize at1024 = initialPanelSize(1024, 576, 1.0f);
    EXPECT_FLOAT_EQ(at1024.width, 307.2f); // 30 % of the width
    EXPECT_FLOAT_EQ(at1024.height, 560.0f);
    EXPECT_FLOAT_EQ(initialPanelSize(640, 400, 1.0f).width, 280.0f) << "never narrower";
    EXPECT_FLOAT_EQ(initialPanelSize(2560, 1440, 1.0f).width, 440.0f) << "nor wider";
    EXPECT_FLOAT_EQ(initialPanelSize(2560, 1440, 2.0f).width, 768.0f) << "text twice as large";
    EXPECT_FLOAT_EQ(initialPanelSize(256, 192, 1.0f).width, 240.0f) << "inside a small window";
}

} // namespace
} // namespace shadelab::viewer
