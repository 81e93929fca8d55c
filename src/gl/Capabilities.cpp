// SPDX-License-Identifier: MIT
#include "gl/Capabilities.h"

#include <optional>

namespace shadelab::gl {

namespace {
std::optional<Capabilities>& overridden() {
    static std::optional<Capabilities> value;
    return value;
}
} // namespace

const Capabilities& capabilities() {
    static const Capabilities platform = platformCapabilities();
    return overridden() ? *overridden() : platform;
}

void overrideCapabilities(const Capabilities& capabilities) {
    overridden() = capabilities;
}

void restoreCapabilities() {
    overridden().reset();
}

} // namespace shadelab::gl
