#include "figures/FigureCommands.h"

#include <cstdio>

namespace shadelab::figures {
static int notBuilt(const char* name) {
    std::fprintf(stderr, "shadelab %s: not built yet\n", name);
    return 1;
}
int compareCommand(const std::vector<std::string>&) { return notBuilt("compare"); }
int plotCommand(const std::vector<std::string>&) { return notBuilt("plot"); }
int pitfallsCommand(const std::vector<std::string>&) { return notBuilt("pitfalls"); }
} // namespace shadelab::figures
