// SPDX-License-Identifier: MIT
// viewer/RestingDetail.h: one sample and level of detail while the camera or an edit moves,
// the window's full sample count at rest, and a resting window that shows what `render
// --samples 4` makes, so the default viewer keeps its picture's quality.

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"

namespace shadelab {
namespace {

TEST(ViewerGlResting, MovingFramesTakeOneSampleAndRestingFramesAll) {
    viewer::ViewerOptions options;
    options.samples = 4;
    std::unique_ptr<viewer::Viewer> v = testing::openViewer("four-spheres", std::move(options));
    v->frame();
    EXPECT_FALSE(v->restingDetail().moving()) << "the first frame rests";
    EXPECT_EQ(v->restingDetail().samplesLastFrame(), 4);
    v->apply(viewer::Look{12.0, 0.0});
    v->frame();
    EXPECT_TRUE(v->restingDetail().moving()) << "the camera turned";
    EXPECT_EQ(v->restingDetail().samplesLastFrame(), 1);
    v->frame();
    EXPECT_FALSE(v->restingDetail().moving()) << "nothing changed since";
    EXPECT_EQ(v->restingDetail().samplesLastFrame(), 4);
    // A discrete edit (a material set, as a key or the panel's button does) is drawn at rest:
    // one frame, the full picture.
    lighting::Material m = v->scene().materialOf(0);
    m.rd = glm::vec3(0.9f, 0.1f, 0.1f);
    v->apply(viewer::SetMaterial{0, m});
    v->frame();
    EXPECT_FALSE(v->restingDetail().moving());
    EXPECT_EQ(v->restingDetail().samplesLastFrame(), 4);
}

// `view` at its default 4 samples, at rest, against `render --samples 4`: the multisampled
// frame is resolved into the window as `render` resolves its framebuffer. One frame, at t = 0,
// since the textures scene spins.
TEST(ViewerGlResting, ARestingDefaultWindowEqualsRenderWithFourSamples) {
    const std::filesystem::path dir = testing::scratchDirectory("resting-msaa");
    for (const char* sceneName : {"four-spheres", "textures"}) {
        const std::string name = sceneName;
        const testing::ProcessResult rendered = testing::runShadelab(
            "render " + name + " --size 320x240 --samples 4 -o '" + (dir / "r.png").string() + "'");
        ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
        const testing::ProcessResult shown =
            testing::runShadelab("view " + name + " --size 320x240 --frames 1 --screenshot '" +
                                 (dir / "v.png").string() + "'");
        ASSERT_EQ(shown.exitCode, 0) << shown.err;
        const io::Image window = io::readPng(dir / "v.png");
        const io::Image headless = io::readPng(dir / "r.png");
        ASSERT_EQ(window.width(), headless.width());
        const std::size_t different = testing::countDifferent(window, headless, 2);
        std::printf("[ measured ] %s at rest, 4 samples: %zu pixels differ by more than 2/255\n",
                    sceneName, different);
        EXPECT_LE(different, 8u) << sceneName;
        // And it is antialiased: 1 sample differs from it along every silhouette.
        const testing::ProcessResult single = testing::runShadelab(
            "render " + name + " --size 320x240 -o '" + (dir / "one.png").string() + "'");
        ASSERT_EQ(single.exitCode, 0) << single.err;
        EXPECT_GT(testing::countDifferent(window, io::readPng(dir / "one.png"), 2), 100u)
            << sceneName;
    }
}

} // namespace
} // namespace shadelab
