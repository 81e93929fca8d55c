// SPDX-License-Identifier: MIT
#include "gl/Limits.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gl/Api.h"

namespace shadelab::gl {

Limits queryLimits() {
    Limits limits{};
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.maxRenderbufferSize);
    GLint viewport[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    limits.maxViewportWidth = viewport[0];
    limits.maxViewportHeight = viewport[1];
    return limits;
}

void checkImageSize(int width, int height) {
    const Limits limits = queryLimits();
    const int maxWidth = std::min(limits.maxRenderbufferSize, limits.maxViewportWidth);
    const int maxHeight = std::min(limits.maxRenderbufferSize, limits.maxViewportHeight);
    if (width < 1 || height < 1 || width > maxWidth || height > maxHeight) {
        throw std::invalid_argument("size " + std::to_string(width) + "x" + std::to_string(height) +
                                    " is outside what this GL driver renders (1x1 to " +
                                    std::to_string(maxWidth) + "x" + std::to_string(maxHeight) +
                                    "); choose a smaller --size");
    }
}

} // namespace shadelab::gl
