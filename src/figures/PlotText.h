// SPDX-License-Identifier: MIT
#pragma once
// Number formatting for plot labels: short, and with a real minus sign.

#include <string>

namespace shadelab::figures {

// "%g", with U+2212 for negative numbers as typeset figures have it.
std::string formatNumber(double value);
// formatNumber plus a degree sign.
std::string formatDegrees(double value);

} // namespace shadelab::figures
