// SPDX-License-Identifier: MIT
#include "figures/PlotText.h"

#include <cmath>
#include <cstdio>

namespace shadelab::figures {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", std::fabs(value));
    return (value < 0.0 ? "\u2212" : "") + std::string(buffer);
}

std::string formatDegrees(double value) {
    return formatNumber(value) + "\u00b0";
}

} // namespace shadelab::figures
