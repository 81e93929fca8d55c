// SPDX-License-Identifier: MIT
// Items 3 and 8 at the scene level: output names made from untrusted scene names, and
// matrices that are not finite at the time rendered.

#include <string>

#include <gtest/gtest.h>

#include "HostileSupport.h"
#include "scene/FiniteCheck.h"
#include "scene/OutputName.h"
#include "scene/SceneLoader.h"

namespace shadelab::hostile {
namespace {

// -- 3. output names ----------------------------------------------------------------------------

TEST(Names, OutputNamesKeepASafeCharacterSet) {
    using scene::defaultOutputName;
    EXPECT_EQ(defaultOutputName("four-spheres", ".png"), "four-spheres.png");
    EXPECT_EQ(defaultOutputName("v1.2_final", ".png"), "v1.2_final.png");
    EXPECT_EQ(defaultOutputName("../escaped", ".png"), "_._escaped.png");
    EXPECT_EQ(defaultOutputName("/etc/passwd", ".png"), "_etc_passwd.png");
    EXPECT_EQ(defaultOutputName("..", ".png"), "_..png");
    EXPECT_EQ(defaultOutputName(".hidden", ".png"), "_hidden.png");
    EXPECT_EQ(defaultOutputName("a\x1b[31mb\nc", ".png"), "a__31mb_c.png");
    EXPECT_EQ(defaultOutputName("caf\xC3\xA9", ".png"), "caf_.png");
    EXPECT_EQ(defaultOutputName("", ".png"), "scene.png");
    EXPECT_EQ(defaultOutputName(std::string(10000, 'n'), ".png"),
              std::string(scene::maxOutputStemBytes, 'n') + ".png");
}

// -- 8. non-finite matrices ---------------------------------------------------------------------

std::string finiteError(const std::string& text, double time, scene::ImageSize size = {64, 64}) {
    const scene::Scene scene = scene::parseScene(text, "bad.json", ".");
    try {
        scene::requireFiniteMatrices(scene, size, time);
    } catch (const scene::SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "finite";
    return "";
}

TEST(Finite, ASpinAtAHugeTimeNamesTheObject) {
    const std::string text = sceneWith(
        R"([{"mesh": "cube", "material": {}},
            {"name": "spinner", "mesh": "sphere", "material": {},
             "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 45}}]}])");
    const scene::Scene scene = scene::parseScene(text, "bad.json", ".");
    EXPECT_NO_THROW(scene::requireFiniteMatrices(scene, {64, 64}, 2.5));
    expectMessage(finiteError(text, 1e308),
                  "built-in scene 'bad': objects[1] ('spinner'): the model matrix at t = 1e+308 "
                  "s is not finite; use a smaller --time",
                  {});
}

TEST(Finite, ACameraAtTheFloatLimitIsRefused) {
    for (const char* eye : {"[3e38, 0, 3e38]", "[-3e38, 0, -3e38]"}) {
        const std::string text =
            sceneWith(R"([{"mesh": "cube", "material": {}}])", "",
                      std::string(R"({"eye": )") + eye + R"(, "target": [0, 0, 0]})");
        expectMessage(finiteError(text, 0),
                      "built-in scene 'bad': camera: the view matrix is not "
                      "finite",
                      {});
    }
}

TEST(Finite, ATargetATinyDistanceFromTheEyeIsRefused) {
    const std::string text = sceneWith(R"([{"mesh": "cube", "material": {}}])", "",
                                       R"({"eye": [0, 0, 0], "target": [1e-45, 0, 0]})");
    expectMessage(finiteError(text, 0), "built-in scene 'bad': camera: the view matrix", {});
}

TEST(Finite, ATinyFieldOfViewIsRefused) {
    const std::string text = sceneWith(R"([{"mesh": "cube", "material": {}}])", "",
                                       R"({"eye": [0, 0, 5], "target": [0, 0, 0], "fovY": 1e-40})");
    expectMessage(finiteError(text, 0), "built-in scene 'bad': camera: the projection matrix", {});
}

TEST(Finite, ATinyScaleMakesTheNormalMatrixInfinite) {
    const std::string text = sceneWith(
        R"([{"mesh": "cube", "material": {}, "transform": [{"scale": 1e-30}, {"scale": 1e-15}]}])");
    expectMessage(finiteError(text, 0), "built-in scene 'bad': objects[0]: the model matrix", {});
}

} // namespace
} // namespace shadelab::hostile
