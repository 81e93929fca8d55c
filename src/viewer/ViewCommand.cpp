#include "viewer/ViewCommand.h"

#include <cstdio>

namespace shadelab::viewer {
int viewCommand(const std::vector<std::string>&) {
    std::fputs("shadelab view: the viewer is not built yet\n", stderr);
    return 1;
}
} // namespace shadelab::viewer
