// SPDX-License-Identifier: MIT
#pragma once
// Grading one model in this process: every probe in every mode drawn on the GPU with the
// candidate, held to the CPU reference of the model it is graded against, and a failing one
// held to each mistake of that model's catalogue (docs/exercises.md).

#include <filesystem>
#include <functional>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "grade/GradeProbes.h"
#include "grade/GradeResult.h"
#include "io/Image.h"
#include "lighting/Material.h"
#include "lighting/Registry.h"
#include "reference/ReferenceRenderer.h"
#include "render/Renderer.h"

namespace shadelab::grade {

// What is graded: a model file, or a built-in model (`builtin:NAME`, which checks the grader).
struct Candidate {
    // Makes every object of a probe scene, whose materials hold the shared values, draw with
    // the candidate. Throws with the file's FILE:LINE:COL: message when it does not compile.
    std::function<void(scene::Scene&)> apply;
};

struct GradeRequest {
    lighting::ModelId against = 0;
    lighting::Material values;                     // MODEL's defaults with --values
    std::optional<std::filesystem::path> pictures; // -o DIR: each failing case's pictures
    std::vector<const Probe*> probes;              // every probe by default
    // Every mode by default; the page leaves flat out (docs/web.md, "The model editor").
    std::vector<lighting::Shading> shadings{std::begin(lighting::allShadings),
                                            std::end(lighting::allShadings)};
};

// One case as drawn: the candidate's picture, the reference and their comparison.
struct DrawnCase {
    const Probe* probe;
    lighting::Shading shading;
    io::Image gpu;
    reference::ReferenceImage reference;
    CaseResult result;
};

// The project's bounds: >= 99.5 % of interior pixels within 2/255, none over 8/255.
bool withinBounds(const io::Image& gpu, const reference::ReferenceImage& reference,
                  CaseResult* result = nullptr);

FileResult gradeCandidate(render::Renderer& renderer, const Candidate& candidate,
                          const GradeRequest& request, const std::string& label);

} // namespace shadelab::grade
