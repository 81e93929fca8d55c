// SPDX-License-Identifier: MIT
#pragma once
// A GL context with no window and no display, over EGL.
//
// It prefers a hardware EGL device (so the same binary uses a GPU where there is one) and
// falls back to Mesa's surfaceless platform (llvmpipe on a machine without a GPU). It asks
// for GL 4.5 core and falls back to 3.3 core. Rendering goes to framebuffer objects.

#include <memory>

#include "platform/Context.h"

namespace shadelab::platform {

class HeadlessContext final : public Context {
public:
    struct Options {
        bool debug = false; // KHR_debug messages to stderr; on by default in debug builds
    };

    // Throws ContextError with a one-line reason when no context can be made.
    explicit HeadlessContext(Options options);
    HeadlessContext();
    ~HeadlessContext() override;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent() override;
    const ContextInfo& info() const override;

private:
    struct Egl;
    std::unique_ptr<Egl> egl_;
    ContextInfo info_;
};

} // namespace shadelab::platform
