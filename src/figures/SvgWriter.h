// SPDX-License-Identifier: MIT
#pragma once
// The SVG back end for Drawing: one self-contained SVG 1.1 document.

#include <string>
#include <string_view>

#include "figures/Drawing.h"

namespace shadelab::figures {

std::string toSvg(const Drawing& drawing);

// &, <, >, " and ' as XML character references, for text and attribute values (HTML too).
std::string escapeXml(std::string_view text);

} // namespace shadelab::figures
