// SPDX-License-Identifier: MIT
// The viewer in a real window (Xvfb here): what it shows is what `shadelab render` makes,
// replayed input moves the camera as the controller says, keys switch models, the Observer
// uploads only on change, a resize keeps spheres round, and R keeps the last good state.

#include <cstdio>
#include <fstream>
#include <iterator>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "ViewerTestSupport.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "reference/ImageCompare.h"
#include "reference/ReferenceRenderer.h"
#include "scene/SceneEdits.h"
#include "scene/SceneLoader.h"

namespace shadelab {
namespace {

using testing::openViewer;
using testing::smallSize;
using viewer::InputEvent;
using viewer::InputKind;

InputEvent key(int code, bool pressed) {
    return {.kind = InputKind::Key, .key = code, .pressed = pressed};
}

// The camera lives in one uniform buffer that every program reads.
std::size_t cameraUploads(render::Renderer& renderer) {
    return renderer.sharedUniforms().cameraUploads();
}

TEST(ViewerGl, WindowScreenshotMatchesTheHeadlessRender) {
    const std::filesystem::path dir = testing::scratchDirectory("match");
    const testing::ProcessResult headless = testing::runShadelab(
        "render four-spheres --size 256x192 -o '" + (dir / "headless.png").string() + "'");
    ASSERT_EQ(headless.exitCode, 0) << headless.err;
    const io::Image expected = io::readPng(dir / "headless.png");

    auto viewer = openViewer("four-spheres");
    // The headless render is at full detail; so is the window for this comparison.
    viewer->renderer().setOptions({.levelOfDetail = false});
    viewer->frame(); // a first frame, so the second is a steady one
    const io::Image shown = viewer->captureFrame();
    ASSERT_EQ(shown.width(), smallSize.width);
    ASSERT_EQ(shown.height(), smallSize.height);

    // Interior pixels (3x3 on one object, by the reference renderer's object ids), as the
    // render tests count them: silhouettes are the rasteriser's business.
    const reference::ReferenceImage ids =
        reference::renderReference(scene::loadScene("four-spheres"), smallSize);
    std::size_t interior = 0, within = 0;
    int maxDifference = 0;
    for (int y = 0; y < shown.height(); ++y) {
        for (int x = 0; x < shown.width(); ++x) {
            if (!reference::isInterior(ids, x, y)) {
                continue;
            }
            const io::Rgba p = shown.at(x, y), q = expected.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            maxDifference = std::max(maxDifference, d);
            ++interior;
            within += d <= 2 ? 1 : 0;
        }
    }
    std::printf("[ measured ] window vs headless: %zu/%zu interior pixels within 2/255, max "
                "difference %d/255, %zu of %d pixels differ at all\n",
                within, interior, maxDifference, testing::countDifferent(shown, expected, 0),
                shown.width() * shown.height());
    EXPECT_GT(interior, 3000u) << "four spheres should cover many interior pixels";
    EXPECT_EQ(within, interior);
    EXPECT_LE(maxDifference, 2);
    EXPECT_LE(testing::countDifferent(shown, expected, 2), 0.01 * shown.width() * shown.height())
        << "silhouettes included, at most 1% of the pixels may differ";
}

TEST(ViewerGl, ASavedSceneRendersAsTheWindowShowedIt) {
    const std::filesystem::path dir = testing::scratchDirectory("save");
    viewer::ViewerOptions options;
    options.saveScene = dir / "tuned.json";
    auto viewer = openViewer("four-spheres", std::move(options));
    // `render` draws full detail; the viewer's level of detail would coarsen the spheres.
    viewer->renderer().setOptions({.levelOfDetail = false});
    viewer->frame();
    // Tune it: Strauss with its preset (Ia 0.2), orbit a quarter turn, zoom in, pan a little.
    viewer->handle(key(GLFW_KEY_6, true));
    viewer->handle(key(GLFW_KEY_6, false));
    viewer->handle(key(GLFW_KEY_O, true));
    viewer->handle(key(GLFW_KEY_O, false));
    const auto mouse = [&](InputKind kind, int button, bool pressed, double x, double y) {
        viewer->handle({.kind = kind, .button = button, .pressed = pressed, .x = x, .y = y});
    };
    mouse(InputKind::CursorMove, 0, false, 100, 100);
    mouse(InputKind::MouseButton, GLFW_MOUSE_BUTTON_LEFT, true, 0, 0);
    mouse(InputKind::CursorMove, 0, false, 160, 140);
    mouse(InputKind::MouseButton, GLFW_MOUSE_BUTTON_LEFT, false, 0, 0);
    mouse(InputKind::MouseButton, GLFW_MOUSE_BUTTON_MIDDLE, true, 0, 0);
    mouse(InputKind::CursorMove, 0, false, 170, 130);
    mouse(InputKind::MouseButton, GLFW_MOUSE_BUTTON_MIDDLE, false, 0, 0);
    viewer->handle({.kind = InputKind::Scroll, .y = 2});
    viewer->frame();
    viewer->handle(key(GLFW_KEY_LEFT_CONTROL, true));
    viewer->handle(key(GLFW_KEY_S, true));
    viewer->handle(key(GLFW_KEY_S, false));
    viewer->handle(key(GLFW_KEY_LEFT_CONTROL, false));
    const io::Image shown = viewer->captureFrame(); // saves, then draws the same frame
    ASSERT_TRUE(std::filesystem::exists(dir / "tuned.json")) << viewer->error();
    EXPECT_EQ(viewer->scene().lights.ambient(), glm::vec3(0.2f));
    EXPECT_EQ(viewer->camera().mode(), viewer::CameraMode::Orbit);

    const testing::ProcessResult rendered =
        testing::runShadelab("render '" + (dir / "tuned.json").string() + "' -o '" +
                             (dir / "render.png").string() + "'");
    ASSERT_EQ(rendered.exitCode, 0) << rendered.err;
    const io::Image expected = io::readPng(dir / "render.png");
    ASSERT_EQ(expected.width(), shown.width()) << "the file has the window's size";
    ASSERT_EQ(expected.height(), shown.height());
    const reference::ReferenceImage ids = reference::renderReference(
        scene::loadScene((dir / "tuned.json").string()), {shown.width(), shown.height()});
    std::size_t interior = 0, within = 0;
    int maxDifference = 0;
    for (int y = 0; y < shown.height(); ++y) {
        for (int x = 0; x < shown.width(); ++x) {
            if (!reference::isInterior(ids, x, y)) {
                continue;
            }
            const io::Rgba p = shown.at(x, y), q = expected.at(x, y);
            const int d = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
            maxDifference = std::max(maxDifference, d);
            ++interior;
            within += d <= 2 ? 1 : 0;
        }
    }
    std::printf("[ measured ] window vs render of the saved file: %zu/%zu interior pixels within "
                "2/255, max difference %d/255, %zu of %d pixels differ at all\n",
                within, interior, maxDifference, testing::countDifferent(shown, expected, 0),
                shown.width() * shown.height());
    EXPECT_GT(interior, 2000u) << "the tuned view should still show the spheres";
    EXPECT_EQ(within, interior);
    EXPECT_LE(testing::countDifferent(shown, expected, 2), 0.01 * shown.width() * shown.height());
    // And the tuning is really in the picture: the scene's own view differs.
    const testing::ProcessResult original = testing::runShadelab(
        "render four-spheres --size 256x192 -o '" + (dir / "original.png").string() + "'");
    ASSERT_EQ(original.exitCode, 0) << original.err;
    EXPECT_GT(testing::countDifferent(io::readPng(dir / "original.png"), expected, 8), 1000u);
}

TEST(ViewerGl, ReplayedInputMovesTheCameraAsExpected) {
    const std::filesystem::path dir = testing::scratchDirectory("replay");
    testing::writeText(dir / "moves.txt", "# W for frames 0-9, then a drag and a scroll\n"
                                          "0 key W down\n"
                                          "10 key W up\n"
                                          "12 mouse move 100 100\n"
                                          "13 mouse down left\n"
                                          "14 mouse move 140 100\n"
                                          "15 mouse up left\n"
                                          "16 scroll 2\n");
    viewer::ViewerOptions options;
    options.input = dir / "moves.txt";
    auto viewer = openViewer("four-spheres", std::move(options));
    const glm::vec3 eye0 = viewer->scene().camera.desc().eye;
    const float speed = viewer->camera().controls().speed;
    for (int i = 0; i < 12; ++i) {
        viewer->frame();
    }
    const glm::vec3 eye = viewer->scene().camera.desc().eye;
    const float expectedDistance = speed * 10.0f / 60.0f; // speed * N * dt, N = 10 frames
    std::printf("[ measured ] eye moved %.6f (expected speed %.2f * 10 * 1/60 = %.6f)\n",
                glm::length(eye - eye0), speed, expectedDistance);
    EXPECT_NEAR(eye.y, eye0.y - expectedDistance, 1e-5f) << "forward is down, -y";
    EXPECT_NEAR(eye.x, eye0.x, 1e-6f);
    EXPECT_NEAR(eye.z, eye0.z, 1e-6f);

    for (int i = 0; i < 6; ++i) {
        viewer->frame();
    }
    const float degreesPerPixel = viewer->camera().controls().degreesPerPixel;
    EXPECT_FLOAT_EQ(viewer->camera().yawDegrees(), 40.0f * degreesPerPixel);
    EXPECT_FLOAT_EQ(viewer->scene().camera.desc().fovYDegrees,
                    60.0f - 2.0f * viewer->camera().controls().fovStepDegrees);
    const glm::vec3 look = viewer->scene().camera.desc().target - viewer->scene().camera.desc().eye;
    EXPECT_GT(look.x, 0.0f) << "dragging right turns right (+x in four-spheres)";
    EXPECT_EQ(viewer->scene().camera.desc().eye, eye) << "looking around does not move the eye";
}

TEST(ViewerGl, SwitchingTheModelWithAKeyChangesThePicture) {
    auto viewer = openViewer("four-spheres");
    const io::Image phong = viewer->captureFrame();
    viewer->handle(key(GLFW_KEY_2, true)); // 2 = lambert: the highlights go
    viewer->handle(key(GLFW_KEY_2, false));
    const io::Image lambert = viewer->captureFrame();
    for (const scene::Object& object : viewer->scene().objects) {
        EXPECT_EQ(lighting::model(viewer->scene().materialOf(object).model).name, "lambert");
    }
    const std::size_t changed = testing::countDifferent(phong, lambert, 2);
    std::printf("[ measured ] phong -> lambert (key 2): %zu pixels changed by more than 2/255, "
                "%zu by more than 32/255\n",
                changed, testing::countDifferent(phong, lambert, 32));
    // Lambert keeps the diffuse term and drops the highlights: exactly those pixels change.
    EXPECT_GT(changed, 100u);
    EXPECT_GT(testing::countDifferent(phong, lambert, 32), 40u) << "the highlights are gone";

    viewer->handle(key(GLFW_KEY_F, true)); // flat shading: facets
    const io::Image flat = viewer->captureFrame();
    EXPECT_EQ(viewer->scene().materialOf(0).shading, lighting::Shading::Flat);
    EXPECT_GT(testing::countDifferent(lambert, flat, 2), 200u);
}

TEST(ViewerGl, TheCameraIsUploadedOncePerChange) {
    auto viewer = openViewer("four-spheres");
    viewer->frame();
    // One model x shading pair; the viewer draws runs of equal spheres instanced, so the pair
    // may have a second, instanced program beside the plain one.
    std::set<std::pair<lighting::ModelId, lighting::Shading>> pairs;
    viewer->renderer().programs().forEach([&pairs](render::LightingProgram& p) {
        pairs.insert({p.model(), p.shading()});
    });
    ASSERT_EQ(pairs.size(), 1u) << "four phong spheres: 1 model x shading pair";
    const std::size_t first = cameraUploads(viewer->renderer());
    EXPECT_EQ(first, 1u);
    for (int i = 0; i < 10; ++i) {
        viewer->frame();
    }
    EXPECT_EQ(cameraUploads(viewer->renderer()), first) << "ten still frames upload nothing";

    viewer->handle(key(GLFW_KEY_W, true));
    for (int i = 0; i < 3; ++i) {
        viewer->frame();
    }
    viewer->handle(key(GLFW_KEY_W, false));
    for (int i = 0; i < 5; ++i) {
        viewer->frame();
    }
    std::printf("[ measured ] camera uploads: %zu after frame 1, %zu after 10 still frames, 3 "
                "moving and 5 still\n",
                first, cameraUploads(viewer->renderer()));
    EXPECT_EQ(cameraUploads(viewer->renderer()), first + 3) << "one upload per moving frame";

    // Two programs (half the spheres on Blinn): a move still uploads once, for both.
    auto material = viewer->scene().materialOf(0);
    material.model = *lighting::findModel("blinn");
    ASSERT_FALSE(viewer->session().setMaterial(0, material));
    viewer->frame();
    const std::size_t twoPrograms = cameraUploads(viewer->renderer());
    viewer->handle({.kind = InputKind::Scroll, .y = 1.0});
    viewer->frame();
    viewer->frame();
    EXPECT_EQ(cameraUploads(viewer->renderer()), twoPrograms + 1);
}

TEST(ViewerGl, AResizeKeepsTheSpheresRound) {
    auto viewer = openViewer("four-spheres");
    const io::Image before = viewer->captureFrame();
    // The north sphere, found walking down the middle column from the top.
    const testing::Blob north0 = testing::blobFrom(before, before.width() / 2, 0, 0, 1);
    ASSERT_GT(north0.width, 10);

    viewer->handle({.kind = InputKind::Resize, .x = 384, .y = 192});
    viewer->frame(); // the window system may take a frame to hand over the new size
    const io::Image wide = viewer->captureFrame();
    ASSERT_EQ(wide.width(), 384);
    ASSERT_EQ(wide.height(), 192);
    const testing::Blob north1 = testing::blobFrom(wide, wide.width() / 2, 0, 0, 1);

    viewer->handle({.kind = InputKind::Resize, .x = 192, .y = 288});
    viewer->frame();
    const io::Image tall = viewer->captureFrame();
    ASSERT_EQ(tall.width(), 192);
    ASSERT_EQ(tall.height(), 288);
    const testing::Blob north2 = testing::blobFrom(tall, tall.width() / 2, 0, 0, 1);

    std::printf("[ measured ] north sphere width/height (from second moments): %.4f at 256x192 "
                "(box %dx%d), %.4f at 384x192 (box %dx%d), %.4f at 192x288 (box %dx%d)\n",
                north0.aspect(), north0.width, north0.height, north1.aspect(), north1.width,
                north1.height, north2.aspect(), north2.width, north2.height);
    // The sphere sits above the view axis, so perspective stretches it a little vertically
    // (about 1/cos of its angle); that stretch is the same at any window shape, since fovY is
    // fixed. A deformed picture would change the ratio with the aspect: 1.33 -> 2.0 -> 0.67.
    EXPECT_NEAR(north1.aspect() / north0.aspect(), 1.0, 0.02);
    EXPECT_NEAR(north2.aspect() / north0.aspect(), 1.0, 0.02);
    EXPECT_NEAR(north0.aspect(), 1.0, 0.06);
    EXPECT_NEAR(north1.height, north0.height, 1.0) << "same window height, same sphere height";
    EXPECT_NEAR(north2.height, north0.height * 288.0 / 192.0, 2.0)
        << "fovY is vertical: the sphere scales with the window's height";
}

TEST(ViewerGl, TabGoesToTheNextBuiltinScene) {
    const auto& builtins = scene::builtinScenes();
    ASSERT_GE(builtins.size(), 2u);
    auto viewer = openViewer(std::string(builtins[0].name));
    viewer->frame();
    viewer->handle(key(GLFW_KEY_TAB, true));
    viewer->frame();
    EXPECT_EQ(viewer->scene().name, builtins[1].name);
    EXPECT_EQ(viewer->scene().camera.desc().eye,
              scene::loadBuiltinScene(builtins[1].name).camera.desc().eye)
        << "a new scene brings its own camera";
    for (std::size_t i = 1; i < builtins.size(); ++i) {
        viewer->handle(key(GLFW_KEY_TAB, true));
        viewer->frame();
    }
    EXPECT_EQ(viewer->scene().name, builtins[0].name) << "Tab wraps round";
}

TEST(ViewerGl, ReloadShowsEditsAndKeepsTheLastGoodStateOnAnError) {
    const std::filesystem::path shaders = testing::scratchDirectory("shaders");
    for (const auto& entry : std::filesystem::directory_iterator(SHADELAB_SOURCE_SHADER_DIR)) {
        std::filesystem::copy_file(entry.path(), shaders / entry.path().filename());
    }
    const std::filesystem::path scenes = shaders.parent_path() / "shadelab-viewer-tests-scenes";
    std::filesystem::create_directories(scenes);
    std::filesystem::copy_file(SHADELAB_SOURCE_SCENE_DIR "/four-spheres.json",
                               scenes / "four-spheres.json",
                               std::filesystem::copy_options::overwrite_existing);
    viewer::ViewerOptions options;
    options.shaderDirectory = shaders;
    auto viewer = openViewer((scenes / "four-spheres.json").string(), std::move(options));
    const io::Image good = viewer->captureFrame();
    viewer->handle(key(GLFW_KEY_W, true));
    viewer->frame();
    viewer->handle(key(GLFW_KEY_W, false));
    const glm::vec3 flownEye = viewer->scene().camera.desc().eye;

    // A syntax error in the GLSL: F5 reports it and changes nothing.
    std::ofstream(shaders / "surface.frag", std::ios::app) << "\nthis is not GLSL;\n";
    const render::Renderer* before = &viewer->renderer();
    viewer->handle(key(GLFW_KEY_F5, true));
    const io::Image afterError = viewer->captureFrame();
    std::printf("[ measured ] reload error shown: %s\n", viewer->error().c_str());
    EXPECT_NE(viewer->error().find("surface.frag"), std::string::npos) << viewer->error();
    EXPECT_EQ(&viewer->renderer(), before) << "the old renderer stays";
    EXPECT_FALSE(viewer->session().usesDiskShaders());

    // Fixed shaders and an edited scene file: F5 takes both, and the camera stays put.
    std::filesystem::copy_file(SHADELAB_SOURCE_SHADER_DIR "/surface.frag", shaders / "surface.frag",
                               std::filesystem::copy_options::overwrite_existing);
    std::string json;
    {
        std::ifstream in(scenes / "four-spheres.json");
        json.assign(std::istreambuf_iterator<char>(in), {});
    }
    json.replace(json.find("\"h\": 40"), 7, "\"h\": 4");
    testing::writeText(scenes / "four-spheres.json", json);
    viewer->handle(key(GLFW_KEY_F5, true));
    viewer->frame();
    EXPECT_TRUE(viewer->error().empty()) << viewer->error();
    EXPECT_TRUE(viewer->session().usesDiskShaders());
    EXPECT_FLOAT_EQ(viewer->scene().materialOf(0).h, 4.0f);
    EXPECT_EQ(viewer->scene().camera.desc().eye, flownEye);
    (void)good;
    (void)afterError;
}

TEST(ViewerGl, ThePanelIsOnlyInScreenshotsWhenAskedFor) {
    viewer::ViewerOptions withPanel;
    withPanel.panel = true;
    withPanel.frames = 3;
    auto viewer = openViewer("four-spheres", std::move(withPanel));
    viewer->frame();
    const io::Image panel = viewer->captureFrame();
    viewer.reset();
    auto plain = openViewer("four-spheres");
    const io::Image scene = plain->captureFrame();
    EXPECT_GT(testing::countDifferent(panel, scene, 8), 2000u) << "--panel draws the panel";
}

TEST(ViewerGl, HInAFramesRunShowsThePanel) {
    const std::filesystem::path dir = testing::scratchDirectory("h-key");
    testing::writeText(dir / "h.txt", "0 key H down\n1 key H up\n");
    viewer::ViewerOptions options;
    options.frames = 3;
    options.input = dir / "h.txt";
    auto viewer = openViewer("four-spheres", std::move(options));
    viewer->frame();
    viewer->frame();
    const io::Image withPanel = viewer->captureFrame();
    viewer.reset();
    auto plain = openViewer("four-spheres");
    const io::Image scene = plain->captureFrame();
    EXPECT_GT(testing::countDifferent(withPanel, scene, 8), 2000u) << "H opened the panel";
}

// The yaw after a replayed drag from (100, 100) to (160, 100), in a --frames run.
float yawAfterReplayedDrag(bool panel) {
    const std::filesystem::path dir = testing::scratchDirectory(panel ? "drag-panel" : "drag");
    testing::writeText(dir / "drag.txt", "0 mouse move 100 100\n"
                                         "2 mouse down left\n"
                                         "3 mouse move 160 100\n"
                                         "4 mouse up left\n");
    viewer::ViewerOptions options;
    options.frames = 6;
    options.panel = panel;
    options.input = dir / "drag.txt";
    auto viewer = openViewer("four-spheres", std::move(options));
    for (int i = 0; i < 6; ++i) {
        viewer->frame();
    }
    return viewer->camera().yawDegrees();
}

TEST(ViewerGl, ReplayedMouseEventsReachThePanel) {
    // Without the panel the drag turns the camera 60 px * 0.15 deg/px; with the panel under
    // the cursor (it covers the small window's left 348 pixels), ImGui takes the press.
    const float free = yawAfterReplayedDrag(false);
    const float overPanel = yawAfterReplayedDrag(true);
    std::printf("[ measured ] yaw after a replayed drag: %.2f deg (no panel), %.2f deg (over "
                "the panel)\n",
                free, overPanel);
    EXPECT_NEAR(free, 9.0f, 1e-3f);
    EXPECT_FLOAT_EQ(overPanel, 0.0f);
}

TEST(ViewerGl, AReplayedClickOnThePanelsArrowFoldsIt) {
    // The panel's window starts at (8, 8); its title bar's fold arrow is about 10 px further
    // in. A click there, replayed in a --frames run, must fold the panel as a person's would.
    const std::filesystem::path dir = testing::scratchDirectory("fold");
    testing::writeText(dir / "click.txt", "0 mouse move 18 17\n2 mouse down left\n"
                                          "3 mouse up left\n");
    testing::writeText(dir / "none.txt", "0 mouse move 18 17\n");
    const auto run = [&](const char* input) {
        viewer::ViewerOptions options;
        options.frames = 6;
        options.panel = true;
        options.input = dir / input;
        auto viewer = openViewer("four-spheres", std::move(options));
        for (int i = 0; i < 5; ++i) {
            viewer->frame();
        }
        return viewer->captureFrame();
    };
    const io::Image open = run("none.txt");
    const io::Image folded = run("click.txt");
    auto plain = openViewer("four-spheres");
    const io::Image scene = plain->captureFrame();
    const std::size_t panelPixels = testing::countDifferent(open, scene, 8);
    const std::size_t foldedPixels = testing::countDifferent(folded, scene, 8);
    std::printf("[ measured ] pixels the panel changes: %zu open, %zu after the replayed click\n",
                panelPixels, foldedPixels);
    EXPECT_GT(panelPixels, 2000u);
    EXPECT_LT(foldedPixels, panelPixels / 4) << "only the folded title bar is left";
}

TEST(ViewerGl, ModelKeysUsePresetsAndGiveTheAmbientBack) {
    auto viewer = openViewer("four-spheres");
    const auto press = [&](int code) {
        viewer->handle(key(code, true));
        viewer->handle(key(code, false));
    };
    press(GLFW_KEY_8); // ashikhmin-shirley: rs 0.05, Ia untouched
    EXPECT_EQ(viewer->scene().materialOf(0).rs, glm::vec3(0.05f));
    EXPECT_EQ(viewer->scene().lights.ambient(), glm::vec3(1.0f));
    press(GLFW_KEY_6); // strauss: Ia 0.2 with it
    EXPECT_EQ(viewer->scene().lights.ambient(), glm::vec3(0.2f));
    EXPECT_FLOAT_EQ(viewer->scene().materialOf(2).smoothness, 0.8f);
    press(GLFW_KEY_3); // phong: the scene's own Ia comes back
    EXPECT_EQ(viewer->scene().lights.ambient(), glm::vec3(1.0f));
    viewer->scene().lights.setAmbient(glm::vec3(0.5f)); // as the panel would
    press(GLFW_KEY_2);
    EXPECT_EQ(viewer->scene().lights.ambient(), glm::vec3(0.5f)) << "a panel edit survives";
}

// The panel's model combo asks the session for one object's model (PanelRequests::models);
// it must give that object what the model keys give every object, and Ia the same rule.
TEST(ViewerGl, TheModelComboAppliesPresetsAsTheModelKeysDo) {
    // What key 6 gives, kept; one viewer at a time, since ImGui has one backend per process.
    std::vector<lighting::Material> keyed;
    glm::vec3 keyedAmbient(0.0f);
    {
        auto byKey = openViewer("four-spheres");
        byKey->handle(key(GLFW_KEY_6, true));
        byKey->handle(key(GLFW_KEY_6, false));
        for (const scene::Object& object : byKey->scene().objects) {
            keyed.push_back(byKey->scene().materialOf(object));
        }
        keyedAmbient = byKey->scene().lights.ambient();
    }
    auto byCombo = openViewer("four-spheres");
    viewer::SceneSession& session = byCombo->session();
    const lighting::ModelId strauss = *lighting::findModel("strauss");
    const glm::vec3 rd = session.scene().materialOf(0).rd;
    ASSERT_FALSE(session.setModel(0, strauss));
    const lighting::Material& first = session.scene().materialOf(0);
    EXPECT_EQ(first.model, strauss);
    EXPECT_FLOAT_EQ(first.smoothness, 0.8f) << "the preset, not the defaults";
    EXPECT_EQ(first.rd, rd) << "its colour stays";
    EXPECT_EQ(first, keyed[0]);
    EXPECT_EQ(session.scene().lights.ambient(), glm::vec3(1.0f))
        << "Ia is the preset's only once every object agrees";
    for (std::size_t i = 1; i < session.scene().objects.size(); ++i) {
        ASSERT_FALSE(session.setModel(i, strauss));
    }
    ASSERT_EQ(keyed.size(), session.scene().objects.size());
    for (std::size_t i = 0; i < keyed.size(); ++i) {
        EXPECT_EQ(session.scene().materialOf(i), keyed[i]) << i;
    }
    EXPECT_EQ(session.scene().lights.ambient(), keyedAmbient);
    EXPECT_EQ(session.scene().lights.ambient(), glm::vec3(0.2f));
    ASSERT_FALSE(session.setModel(2, *lighting::findModel("ashikhmin-shirley")));
    EXPECT_EQ(session.scene().materialOf(2).rs, glm::vec3(0.05f));
    EXPECT_EQ(session.scene().lights.ambient(), glm::vec3(1.0f)) << "the file's Ia comes back";
}

} // namespace
} // namespace shadelab
