// SPDX-License-Identifier: MIT
#pragma once
// JSON text that the commands print themselves (`pick --json`, `bench --scene --json`).

#include <string>

namespace shadelab::app {

// `text` as a JSON string literal, quotes, backslashes and control characters escaped.
std::string jsonQuoted(const std::string& text);

} // namespace shadelab::app
