// SPDX-License-Identifier: MIT
#pragma once
// A small XML well-formedness checker for the figure tests, so that "the SVG parses as XML"
// needs no extra package. It checks what the writers could get wrong: tags nest and match,
// attributes are quoted, entities are known, there is one root element.

#include <string>
#include <string_view>

namespace shadelab::testing {

// Empty when `xml` is well-formed; otherwise what is wrong and the byte offset.
std::string xmlProblem(std::string_view xml);

} // namespace shadelab::testing
