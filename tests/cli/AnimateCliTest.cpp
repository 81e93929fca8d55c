// SPDX-License-Identifier: MIT
// `shadelab animate`: every frame is the picture `render --time` gives for its time, in a GIF,
// a folder of PNGs or an MP4; a re-run resumes; a mistake writes nothing.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "GifFrames.h"
#include "RunShadelab.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

// How far a decoded frame is from the render it came from, over every channel of every pixel.
struct Difference {
    double withinTwo = 1.0;   // the share of channels within 2/255
    double withinEight = 1.0; // the share within 8/255
    double mean = 0.0;        // the mean difference, in 1/255
    int largest = 0;          // the largest difference, in 1/255
};

Difference difference(const io::Image& a, const io::Image& b) {
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    Difference d;
    int close = 0, near = 0, channels = 0;
    long long total = 0;
    for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
        for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
            const io::Rgba p = a.at(x, y), q = b.at(x, y);
            for (const int delta : {p.r - q.r, p.g - q.g, p.b - q.b}) {
                close += std::abs(delta) <= 2 ? 1 : 0;
                near += std::abs(delta) <= 8 ? 1 : 0;
                total += std::abs(delta);
                d.largest = std::max(d.largest, std::abs(delta));
                ++channels;
            }
        }
    }
    d.withinTwo = channels ? static_cast<double>(close) / channels : 0.0;
    d.withinEight = channels ? static_cast<double>(near) / channels : 0.0;
    d.mean = channels ? static_cast<double>(total) / channels : 0.0;
    return d;
}

// `render SCENE --time T` at the size and samples of the animation.
io::Image renderAt(const Sandbox& sandbox, const std::string& scene, double time,
                   const std::string& samples, const std::string& size = "64x48") {
    char t[32];
    std::snprintf(t, sizeof t, "%.17g", time);
    const RunResult r = sandbox.run({"render", scene, "--time", t, "--size", size, "--samples",
                                     samples, "-o", "render-at.png"});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    io::Image image = io::readPng(sandbox.dir() / "render-at.png");
    std::filesystem::remove(sandbox.dir() / "render-at.png");
    return image;
}

TEST(AnimateCli, AGifOfTheTriangleDecodesToTheFramesRenderGivesAtEachTime) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"animate", "triangle", "--from", "0", "--to", "1", "--fps",
                                     "8", "--size", "64x48", "--samples", "4", "-o", "spin.gif"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("8 frames at 64x48"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, ""); // no progress bar where stderr is not a terminal
    // The frames folder has done its work and is gone.
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"spin.gif"});

    const GifFile gif = readGif(sandbox.dir() / "spin.gif");
    ASSERT_EQ(gif.frames.size(), 8u);
    EXPECT_TRUE(gif.loops);
    int hundredths = 0;
    for (std::size_t i = 0; i < gif.frames.size(); ++i) {
        const io::Image expected = renderAt(sandbox, "triangle", static_cast<double>(i) / 8.0, "4");
        // The triangle's frames hold two colours and the five blends of 4x MSAA between them,
        // far fewer than a GIF's 256, so the palette holds every one: each channel within
        // 2/255 (libimagequant may round a colour), stricter than the project's standard.
        const Difference d = difference(gif.frames[i].image, expected);
        EXPECT_EQ(d.withinTwo, 1.0) << "frame " << i;
        EXPECT_LE(d.largest, 2) << "frame " << i;
        hundredths += gif.frames[i].delayHundredths;
    }
    // 8 fps is 12.5 hundredths a frame: 13 and 12 alternate, and the loop lasts 1 s.
    EXPECT_EQ(hundredths, 100);
    // The triangle spins: a GIF of one frame eight times over could not pass the loop above,
    // and this says the spin is big enough for that to matter.
    EXPECT_LT(difference(gif.frames[0].image, gif.frames[7].image).withinTwo, 0.95);
}

TEST(AnimateCli, AGifOfManyColoursKeepsCloseToTheRenderThroughItsPalette) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"animate", "showcase", "--to", "0.5", "--fps", "4", "--size",
                                     "96x54", "-o", "showcase.gif"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const GifFile gif = readGif(sandbox.dir() / "showcase.gif");
    ASSERT_EQ(gif.frames.size(), 2u);
    for (std::size_t i = 0; i < gif.frames.size(); ++i) {
        // Textures, a sky and lit gradients are thousands of colours for 256 palette entries.
        // The bound of a good palette (measured: mean 0.68/255, 99.5 % within 8/255, at most
        // 18/255): a mean within 1/255, 99 % of channels within 8/255, none over 32/255. A
        // palette of 64 colours fails all three (mean 1.56/255, 96 % within 8/255, 46/255).
        const Difference d =
            difference(gif.frames[i].image, renderAt(sandbox, "showcase", i / 4.0, "4", "96x54"));
        EXPECT_LE(d.mean, 1.0) << "frame " << i;
        EXPECT_GE(d.withinEight, 0.99) << "frame " << i;
        EXPECT_LE(d.largest, 32) << "frame " << i;
    }
}

TEST(AnimateCli, AFolderHoldsEveryFramePixelForPixelAsRenderDrawsIt) {
    Sandbox sandbox;
    const RunResult r = sandbox.run({"animate", "triangle", "--from", "0.5", "--to", "1.5", "--fps",
                                     "4", "--size", "64x48", "-o", "frames/"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int i = 0; i < 4; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%04d.png", i);
        const io::Image frame = io::readPng(sandbox.dir() / "frames" / name);
        // The default samples are 4, as for compare and sweep, so render is asked for 4 too.
        EXPECT_EQ(frame.bytes(), renderAt(sandbox, "triangle", 0.5 + i / 4.0, "4").bytes()) << name;
    }
    EXPECT_FALSE(std::filesystem::exists(sandbox.dir() / "frames" / "frame-0004.png"));
    EXPECT_TRUE(std::filesystem::exists(sandbox.dir() / "frames" / "animate.txt"));
    // A rerun with --quiet reuses them all and says nothing at all.
    const RunResult quiet = sandbox.run({"animate", "triangle", "--from", "0.5", "--to", "1.5",
                                         "--fps", "4", "--size", "64x48", "-o", "frames", "-q"});
    EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
    EXPECT_EQ(quiet.out + quiet.err, "");
}

// Two spheres, red at +x and blue at -x, seen from the camera at EYE: the orbit's picture.
std::string spheres(const std::string& eye) {
    return R"({"camera": {"eye": )" + eye + R"(, "target": [0, 0, 0], "fovY": 50},
"lights": [{"type": "point", "position": [0, 4, 0]}],
"objects": [
  {"mesh": "sphere", "material": {"rd": [0.8, 0.1, 0.1]}, "transform": [{"translate": [1, 0, 0]}]},
  {"mesh": "sphere", "material": {"rd": [0.1, 0.1, 0.8]}, "transform": [{"translate": [-1, 0, 0]}]}
]})";
}

TEST(AnimateCli, OrbitTurnsTheCameraCounterClockwiseAboutItsTarget) {
    Sandbox sandbox;
    sandbox.write("spheres.json", spheres("[0, 1, 5]"));
    // +90 degrees about +y, counter-clockwise seen from above, takes (0, 1, 5) to (5, 1, 0).
    sandbox.write("turned.json", spheres("[5, 1, 0]"));
    const RunResult r =
        sandbox.run({"animate", "spheres.json", "--to", "2", "--fps", "1", "--orbit", "90",
                     "--size", "64x48", "--samples", "1", "-o", "orbit/"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const io::Image first = io::readPng(sandbox.dir() / "orbit" / "frame-0000.png");
    const io::Image turned = io::readPng(sandbox.dir() / "orbit" / "frame-0001.png");
    EXPECT_EQ(first.bytes(), renderAt(sandbox, "spheres.json", 0.0, "1").bytes());
    // cos 90 degrees is 6e-17 in double, so the eye is not exactly (5, 1, 0): the standard
    // thresholds, not equality.
    const Difference d = difference(turned, renderAt(sandbox, "turned.json", 1.0, "1"));
    EXPECT_GE(d.withinTwo, 0.995);
    EXPECT_LE(d.largest, 8);
    EXPECT_LT(difference(first, turned).withinTwo, 0.9); // the turn changed the picture
}

TEST(AnimateCli, ARerunRendersOnlyTheMissingFramesAndOtherSettingsAreRefused) {
    Sandbox sandbox;
    const std::vector<std::string> args{"animate", "triangle", "--to",  "1",  "--fps",
                                        "6",       "--size",   "32x24", "-o", "seq"};
    std::filesystem::create_directory(sandbox.dir() / "seq");
    const RunResult first = sandbox.run(args);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("(0 reused)"), std::string::npos) << first.out;
    const auto frame = [&](int i) {
        char name[32];
        std::snprintf(name, sizeof name, "frame-%04d.png", i);
        return sandbox.dir() / "seq" / name;
    };
    const std::vector<std::uint8_t> second = io::readPng(frame(2)).bytes();
    // A frame from before the rerun is kept as it is; a stand-in with other pixels shows that.
    io::writePng(frame(0), io::Image(32, 24, io::Rgba{1, 2, 3, 255}));
    std::filesystem::remove(frame(2));
    std::filesystem::remove(frame(4));
    const RunResult again = sandbox.run(args);
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_NE(again.out.find("(4 reused)"), std::string::npos) << again.out;
    EXPECT_EQ(io::readPng(frame(2)).bytes(), second);
    EXPECT_TRUE(std::filesystem::exists(frame(4)));
    EXPECT_EQ(io::readPng(frame(0)).at(0, 0), (io::Rgba{1, 2, 3, 255}));

    // Other settings over the same folder would mix two animations: refused, nothing touched.
    std::vector<std::string> faster = args;
    faster[5] = "12";
    const RunResult refused = sandbox.run(faster);
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_EQ(refused.err, "shadelab animate: error: seq: holds the frames of another animation "
                           "(--fps 6, not 12); remove the folder to start again, or choose "
                           "another -o\n");
    EXPECT_FALSE(std::filesystem::exists(frame(6)));
}

} // namespace
} // namespace shadelab::testing
