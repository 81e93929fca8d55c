// shadelab bench: see BenchEngine.cpp. Placeholder entry until the benchmark lands.

#include <cstdio>

#include "app/Commands.h"

namespace shadelab::app {

int benchCommand(const Args&) {
    std::fputs("shadelab bench: not built yet\n", stderr);
    return 1;
}

} // namespace shadelab::app
