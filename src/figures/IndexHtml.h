// SPDX-License-Identifier: MIT
#pragma once
// DIR/index.html for `shadelab pitfalls`: every figure with its one-line caption.

#include <string>
#include <vector>

namespace shadelab::figures {

struct IndexEntry {
    std::string image; // file name relative to the page
    std::string title;
    std::string caption;
};

std::string indexHtml(const std::string& pageTitle, const std::vector<IndexEntry>& entries);

} // namespace shadelab::figures
