// SPDX-License-Identifier: MIT
// `shadelab --version`: the version, the GL renderer that headless rendering would use, and
// the licences (LICENSE, THIRD-PARTY.md). Without GL it says so and still succeeds: the
// version of a program is worth knowing most when it does not work.

#include <cstdio>
#include <exception>

#include "app/Commands.h"
#include "app/Version.h"
#include "platform/HeadlessContext.h"

namespace shadelab::app {

int versionCommand(const Args& args) {
    if (!args.empty()) {
        std::fprintf(stderr, "shadelab: error: --version takes no arguments\n");
        return 2;
    }
    std::printf("shadelab %s\n", versionText);
    try {
        const platform::HeadlessContext context;
        const platform::ContextInfo& info = context.info();
        std::printf("OpenGL: %s, %s, through %s\n", info.renderer.c_str(), info.version.c_str(),
                    info.backend.c_str());
    } catch (const std::exception& e) {
        std::printf("OpenGL: none here (%s); render, animate, pick and the figures need headless "
                    "EGL (Mesa: libegl-mesa0, libgl1-mesa-dri)\n",
                    e.what());
    }
    std::printf("licence: MIT (LICENSE), copyright the shadelab authors\n"
                "linked libraries (THIRD-PARTY.md lists every dependency):\n");
    for (const char* library : linkedLicences) {
        std::printf("  %s\n", library);
    }
    return 0;
}

} // namespace shadelab::app
