// SPDX-License-Identifier: MIT
// The desktop: every context we make is 3.3 core or newer (platform/), which has geometry
// shaders and depth readback.

#include "gl/Capabilities.h"

namespace shadelab::gl {

Capabilities platformCapabilities() {
    return {};
}

} // namespace shadelab::gl
