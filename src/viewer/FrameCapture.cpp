// SPDX-License-Identifier: MIT
#include "viewer/FrameCapture.h"

#include <cstdio>

#include "io/PngFile.h"
#include "scene/OutputName.h"

namespace shadelab::viewer {

bool FrameCapture::wantsImage(bool lastBatchFrame) const {
    return capturing_ || screenshotRequested_ ||
           (lastBatchFrame && options_.screenshot.has_value());
}

bool FrameCapture::panelInImage(bool panelShown) const {
    // A --frames run's screenshot has the panel when it is shown (--panel, or H in the
    // replay); a window's F12 only with --panel, so it matches `render` by default.
    return options_.batch ? panelShown : options_.panel;
}

void FrameCapture::beforePanel(const render::DefaultFramebufferTarget& target, bool lastBatchFrame,
                               bool panelShown) {
    if (wantsImage(lastBatchFrame) && !panelInImage(panelShown)) {
        captured_ = target.readBack(); // before the panel, so it matches `render`
    }
}

void FrameCapture::afterPanel(const render::DefaultFramebufferTarget& target, bool lastBatchFrame,
                              bool panelShown) {
    if (wantsImage(lastBatchFrame) && panelInImage(panelShown)) {
        captured_ = target.readBack();
    }
}

std::optional<std::string> FrameCapture::saveRequested(const std::string& sceneName) {
    if (!screenshotRequested_) {
        return std::nullopt;
    }
    screenshotRequested_ = false;
    // F12 in a window writes --screenshot if given; in a --frames run that file is the last
    // frame's, so F12 gets a numbered file of its own.
    const std::filesystem::path path = !options_.batch && options_.screenshot
                                           ? *options_.screenshot
                                           : nextScreenshotPath(sceneName);
    io::writePng(path, captured_);
    return "saved " + path.string() + " (" + std::to_string(captured_.width()) + "x" +
           std::to_string(captured_.height()) + ")";
}

std::filesystem::path FrameCapture::nextScreenshotPath(const std::string& sceneName) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "-%03d.png", ++screenshotsSaved_);
    // The scene's name is untrusted text: only its safe characters make the file name.
    return scene::outputStem(sceneName) + "-view" + suffix;
}

} // namespace shadelab::viewer
