// SPDX-License-Identifier: MIT
#include "viewer/Viewer.h"

namespace shadelab::viewer {

std::filesystem::path sourceShaderDirectory() {
    return SHADELAB_SOURCE_SHADER_DIR;
}

} // namespace shadelab::viewer
