// SPDX-License-Identifier: MIT
#pragma once
// What `shadelab grade` draws for a FILE: the model file it names, with the values its
// parameters share with MODEL, or, for `builtin:NAME`, a built-in model (docs/exercises.md).

#include <string>

#include "grade/GradeFile.h"

namespace shadelab::grade {

// Throws with the file's FILE:LINE:COL: message when it cannot be read.
Candidate loadCandidate(const std::string& file, const GradeRequest& request);

} // namespace shadelab::grade
