// SPDX-License-Identifier: MIT
#pragma once
// What grading one file found (docs/exercises.md, "Reading the report"): its cases and its
// verdict, as the grading process hands them to the batch and as --json writes them.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace shadelab::grade {

struct CaseResult {
    std::string probe, mode; // "light-behind", "phong"
    bool pass = false;
    double within = 0.0;   // the share of interior pixels within 2/255
    int maxDifference = 0; // in 1/255 steps
};

enum class Verdict { Pass, Fail, Error, Timeout, Crash };

struct FileResult {
    std::string file; // as given on the command line
    Verdict verdict = Verdict::Crash;
    std::vector<CaseResult> cases;
    // FAIL: 'it matches the mistake "..."' or where it differs; ERROR: FILE:LINE:COL: message;
    // CRASH: how the process ended.
    std::string detail;
    double seconds = 0.0;
    int passed() const;
};

// The case line and the verdict line of the report (docs/exercises.md).
std::string caseLine(const CaseResult& c);
std::string verdictLine(const FileResult& r);
const char* verdictName(Verdict v);

nlohmann::json toJson(const FileResult& r);
FileResult fileResultFromJson(const nlohmann::json& j);

} // namespace shadelab::grade
