// SPDX-License-Identifier: MIT
#pragma once
// Reading frames back: for a test (Viewer::captureFrame), for F12, and for the last frame of a
// --frames run. It decides when a frame is read and whether the panel is in it, names F12's
// numbered files, and writes them. A screenshot matches `render` unless the panel is asked for.

#include <filesystem>
#include <optional>
#include <string>

#include "io/Image.h"
#include "render/RenderTarget.h"

namespace shadelab::viewer {

class FrameCapture {
public:
    struct Options {
        bool batch = false;                              // a --frames run
        bool panel = false;                              // --panel
        std::optional<std::filesystem::path> screenshot; // --screenshot
    };
    explicit FrameCapture(Options options) : options_(std::move(options)) {}

    void requestScreenshot() { screenshotRequested_ = true; }
    void setCapturing(bool capturing) { capturing_ = capturing; }

    // Around the panel of one frame: before it (read back unless the panel belongs in the
    // picture), then after it. `lastBatchFrame` is the --frames run's last frame.
    void beforePanel(const render::DefaultFramebufferTarget& target, bool lastBatchFrame,
                     bool panelShown);
    void afterPanel(const render::DefaultFramebufferTarget& target, bool lastBatchFrame,
                    bool panelShown);
    // F12's file, if it was pressed this frame; `sceneName` makes the numbered name. Returns a
    // message for the console, or throws io::IoError.
    std::optional<std::string> saveRequested(const std::string& sceneName);

    const io::Image& image() const { return captured_; }

private:
    bool wantsImage(bool lastBatchFrame) const;
    bool panelInImage(bool panelShown) const;
    std::filesystem::path nextScreenshotPath(const std::string& sceneName);

    Options options_;
    bool screenshotRequested_ = false;
    bool capturing_ = false;
    int screenshotsSaved_ = 0;
    io::Image captured_;
};

} // namespace shadelab::viewer
