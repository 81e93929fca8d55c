// SPDX-License-Identifier: MIT
#pragma once
// Why a file failed: the mistake of the catalogue it matches by the project's bounds, or,
// when it matches none, where it differs from the reference (docs/exercises.md).

#include <string>
#include <vector>

#include "grade/GradeFile.h"

namespace shadelab::grade {

// 'it matches the mistake "..."', or 'it matches no mistake of the catalogue; it differs in ...'.
std::string diagnose(const std::vector<DrawnCase>& cases, const GradeRequest& request);

} // namespace shadelab::grade
