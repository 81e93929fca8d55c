// SPDX-License-Identifier: MIT
// The OBJ quirk files of issue 21 (scripts/make-obj-quirks.py) drawn by the GPU against the
// CPU reference, head-on and lit, within the usual targets (ReferenceCheck.h); and the concave
// polygons' coverage: the 7-gon and the 100-gon, ear-clipped, cover exactly the pixels their
// hand-made triangulations cover, in the reference's picture.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

scene::Scene quirkScene(const std::string& file) {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 0, 2.6], "target": [0, 0, 0], "fovY": 45},
      "ambient": 0.2,
      "lights": [{"type": "point", "position": [1, 1.5, 3]}],
      "objects": [{"name": "quirk", "mesh": {"file": ")" +
                                 file + R"("},
                   "material": {"model": "phong", "rd": [0.7, 0.5, 0.3], "rs": 0.4, "h": 20}}]
    })",
                             "quirk.json", SHADELAB_OBJ_QUIRKS_DIR);
}

TEST(ObjQuirksMatch, EveryReadableQuirkFileMatchesTheReference) {
    for (const char* file : {"dangling-vn.obj", "nan-vn.obj", "dangling-vt.obj", "cr-only.obj",
                             "bom-crlf.obj", "concave-7gon.obj", "polygon-100.obj"}) {
        scene::Scene scene = quirkScene(file);
        const testing::ReferenceCheck check =
            expectMatchesReference(scene, {128, 128}, std::string("quirk-") + file);
        EXPECT_GT(check.objects.interiorPixels, 2000u) << file << " should fill the picture";
    }
}

// Pixels the object covers in one reference picture but not the other.
int coverageDifference(const std::string& a, const std::string& b, int& covered) {
    const scene::ImageSize size{160, 160};
    const reference::ReferenceImage first = reference::renderReference(quirkScene(a), size);
    const reference::ReferenceImage second = reference::renderReference(quirkScene(b), size);
    int differ = 0;
    covered = 0;
    for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
            covered += first.objectAt(x, y) >= 0;
            differ += (first.objectAt(x, y) >= 0) != (second.objectAt(x, y) >= 0);
        }
    }
    return differ;
}

TEST(ObjQuirksMatch, ConcavePolygonsCoverWhatTheirKnownTriangulationsCover) {
    int covered = 0;
    EXPECT_EQ(coverageDifference("concave-7gon.obj", "concave-7gon-known.obj", covered), 0);
    EXPECT_GT(covered, 3000);
    EXPECT_EQ(coverageDifference("polygon-100.obj", "polygon-100-known.obj", covered), 0);
    EXPECT_GT(covered, 5000);
}

} // namespace
} // namespace shadelab
