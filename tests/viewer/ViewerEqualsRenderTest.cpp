// SPDX-License-Identifier: MIT
// The window draws what `render` draws, at every size (docs/viewer.md): `view SCENE --size WxH
// --samples 1 --frames 1 --screenshot` against `render SCENE --size WxH`, for the scenes where
// level of detail used to change the picture. Every pixel is compared, not only the interior
// ones of the reference bounds (which would need the CPU reference's object ids, far too slow
// for the forest at 1280x720): at most 8 pixels of the whole picture may differ by more than
// 2/255, which is stricter than ">= 99.5 % of interior pixels within 2/255, none over 8/255,
// a few silhouette pixels".

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"

namespace shadelab {
namespace {

struct Difference {
    std::size_t within2 = 0;
    int largest = 0;
    std::size_t differentPixels = 0; // by more than 2/255
};

Difference compare(const io::Image& shown, const io::Image& rendered) {
    Difference d;
    for (int y = 0; y < shown.height(); ++y) {
        for (int x = 0; x < shown.width(); ++x) {
            const io::Rgba p = shown.at(x, y), q = rendered.at(x, y);
            const int channel =
                std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            d.differentPixels += channel > 2 ? 1 : 0;
            d.within2 += channel <= 2 ? 1 : 0;
            d.largest = std::max(d.largest, channel);
        }
    }
    return d;
}

void expectWindowEqualsRender(const std::string& sceneName, scene::ImageSize size) {
    const std::string label =
        sceneName + " at " + std::to_string(size.width) + "x" + std::to_string(size.height);
    const std::filesystem::path dir =
        testing::scratchDirectory("equals-" + sceneName + std::to_string(size.width));
    const std::string sizeText = std::to_string(size.width) + "x" + std::to_string(size.height);
    const testing::ProcessResult rendered =
        testing::runShadelab("render " + sceneName + " --size " + sizeText + " -o '" +
                             (dir / "render.png").string() + "'");
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    const testing::ProcessResult shown = testing::runShadelab(
        "view " + sceneName + " --size " + sizeText + " --samples 1 --frames 1 --screenshot '" +
        (dir / "view.png").string() + "'");
    ASSERT_EQ(shown.exitCode, 0) << shown.err;
    const io::Image window = io::readPng(dir / "view.png");
    const io::Image headless = io::readPng(dir / "render.png");
    ASSERT_EQ(window.width(), size.width) << label;
    ASSERT_EQ(window.height(), size.height) << label;
    const Difference d = compare(window, headless);
    const std::size_t pixels = static_cast<std::size_t>(size.width) * size.height;
    std::printf("[ measured ] %s: %zu/%zu pixels within 2/255, %zu differ by more, the largest "
                "by %d/255\n",
                label.c_str(), d.within2, pixels, d.differentPixels, d.largest);
    EXPECT_LE(d.differentPixels, 8u) << label << ": at most a few silhouette pixels";
}

// One test per scene, each at every size; 1280x720 is where LOD used to agree already, and it
// costs the most, so it is checked once per scene too.
void atEverySize(const std::string& sceneName) {
    for (const scene::ImageSize size :
         {scene::ImageSize{320, 240}, scene::ImageSize{640, 360}, scene::ImageSize{1280, 720}}) {
        expectWindowEqualsRender(sceneName, size);
    }
}

TEST(ViewerEqualsRender, FourSpheres) {
    atEverySize("four-spheres");
}
TEST(ViewerEqualsRender, Textures) {
    atEverySize("textures");
}
TEST(ViewerEqualsRender, Forest) {
    atEverySize("forest");
}
TEST(ViewerEqualsRender, Showcase) {
    atEverySize("showcase");
}

} // namespace
} // namespace shadelab
