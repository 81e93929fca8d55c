// SPDX-License-Identifier: MIT
#include "app/AnimateFrames.h"

#include <memory>
#include <string>

#include "app/Interrupt.h"
#include "io/PngFile.h"
#include "platform/HeadlessContext.h"
#include "render/Renderer.h"
#include "scene/FiniteCheck.h"
#include "scene/SceneLoader.h"

namespace shadelab::app {
namespace {

// The GL side, made when the first missing frame needs it: a resumed run whose frames are all
// there starts no EGL at all.
struct FrameRenderer {
    platform::HeadlessContext context;
    render::Renderer renderer;
    render::FramebufferTarget target;
    FrameRenderer(scene::ImageSize size, int samples) : target(size.width, size.height, samples) {}
};

// Puts the camera where frame i sees from: the scene's own, turned by --orbit.
void placeCamera(scene::Scene& scene, const scene::CameraDesc& base, const cli::AnimationPlan& plan,
                 int frame) {
    if (plan.orbitDegreesPerSecond != 0.0) {
        scene.camera.setDesc(cli::orbitedCamera(base, plan.orbitDegreesAt(frame)));
    }
}

} // namespace

void requireFiniteFrames(cli::SceneRequest& request, const cli::AnimationPlan& plan) {
    const scene::CameraDesc base = request.scene.camera.desc();
    for (int i = 0; i < plan.frames; ++i) {
        placeCamera(request.scene, base, plan, i);
        try {
            scene::requireFiniteMatrices(request.scene, request.size, plan.timeOf(i));
        } catch (const scene::SceneError& e) {
            // The message names the time already; the frame's number says which file it is.
            throw scene::SceneError(e.what() + std::string(" (frame ") + std::to_string(i) + ")");
        }
    }
    request.scene.camera.setDesc(base);
}

void renderFrames(cli::SceneRequest& request, const cli::AnimationPlan& plan, int samples,
                  const FrameFolder& folder, Progress& progress, FrameCount& count) {
    const scene::CameraDesc base = request.scene.camera.desc();
    std::unique_ptr<FrameRenderer> gl;
    bool opened = false;
    for (int i = 0; i < plan.frames; ++i) {
        if (folder.hasFrame(i)) {
            ++count.reused;
            progress.update(i + 1, count.reused);
            continue;
        }
        stopIfInterrupted();
        if (!gl) {
            gl = std::make_unique<FrameRenderer>(request.size, samples);
        }
        placeCamera(request.scene, base, plan, i);
        gl->renderer.render(request.scene, gl->target, plan.timeOf(i));
        const io::Image image = gl->target.readBack();
        if (!opened) {
            folder.open();
            opened = true;
        }
        io::writePng(folder.frameFile(i), image);
        ++count.rendered;
        progress.update(i + 1, count.reused);
    }
    request.scene.camera.setDesc(base);
}

int completeFrames(const FrameFolder& folder, int frames) {
    int complete = 0;
    for (int i = 0; i < frames; ++i) {
        complete += folder.hasFrame(i) ? 1 : 0;
    }
    return complete;
}

} // namespace shadelab::app
