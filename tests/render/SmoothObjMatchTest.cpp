// SPDX-License-Identifier: MIT
// An OBJ file with "normals": "smooth" (the project's vase) against the CPU reference, in every
// shading mode: both read the same MeshData, so the smoothed normals must agree pixel for pixel
// within the usual targets (ReferenceCheck.h), as the built-in meshes do.

#include <gtest/gtest.h>

#include "GlTestEnvironment.h"
#include "ReferenceCheck.h"
#include "lighting/Registry.h"
#include "scene/SceneLoader.h"
#include "scene/loader/AssetReader.h"

namespace shadelab {
namespace {

using testing::expectMatchesReference;

// The vase close up and turned a little, lit from the side so its flutes shade; the model is
// the one compiled into the binary, as the built-in vase scene finds it.
scene::Scene smoothVase() {
    return scene::parseScene(R"({
      "camera": {"eye": [0, 0.6, 2.9], "target": [0, 0, 0], "fovY": 45},
      "ambient": 0.2,
      "lights": [{"type": "point", "position": [-2.5, 2, 3], "attenuation": [1, 0, 0.02]},
                 {"type": "directional", "direction": [1, -0.3, -0.5], "color": 0.4}],
      "objects": [{"name": "vase", "mesh": {"file": "models/vase.obj", "normals": "smooth",
                                            "creaseDegrees": 30},
                   "material": {"model": "blinn", "rd": [0.72, 0.32, 0.18], "rs": 0.6, "h": 60},
                   "transform": [{"spin": {"axis": [0, 1, 0], "degreesPerSecond": 18}}]}]
    })",
                             "smooth-vase", ".", scene::loader::AssetSource::Embedded);
}

TEST(SmoothObjMatch, ASmoothVaseMatchesTheReferenceInEveryShadingMode) {
    for (const lighting::Shading shading : lighting::allShadings) {
        scene::Scene scene = smoothVase();
        scene.overrideShading(shading);
        const testing::ReferenceCheck check = expectMatchesReference(
            scene, {160, 120}, "smooth-vase-" + std::string(lighting::shadingName(shading)), 2.0);
        EXPECT_GT(check.objects.interiorPixels, 3000u) << "the vase should fill the picture";
    }
}

} // namespace
} // namespace shadelab
