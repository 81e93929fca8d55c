// SPDX-License-Identifier: MIT
// The report's lines and the JSON of one file's result (GradeResult.h).

#include "grade/GradeResult.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace shadelab::grade {

int FileResult::passed() const {
    int n = 0;
    for (const CaseResult& c : cases) {
        n += c.pass ? 1 : 0;
    }
    return n;
}

const char* verdictName(Verdict v) {
    switch (v) {
    case Verdict::Pass:
        return "PASS";
    case Verdict::Fail:
        return "FAIL";
    case Verdict::Error:
        return "ERROR";
    case Verdict::Timeout:
        return "TIMEOUT";
    case Verdict::Crash:
        break;
    }
    return "CRASH";
}

std::string caseLine(const CaseResult& c) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-16s %-8s %s  %5.1f%% within 2/255, max %d/255",
                  c.probe.c_str(), c.mode.c_str(), c.pass ? "PASS" : "FAIL", 100.0 * c.within,
                  c.maxDifference);
    return line;
}

std::string verdictLine(const FileResult& r) {
    std::string line = r.file + ": " + verdictName(r.verdict);
    switch (r.verdict) {
    case Verdict::Pass:
    case Verdict::Fail:
        line += " " + std::to_string(r.passed()) + "/" + std::to_string(r.cases.size());
        return r.detail.empty() ? line : line + "; " + r.detail;
    case Verdict::Error:
        return line + " " + r.detail;
    case Verdict::Timeout:
    case Verdict::Crash:
        break;
    }
    return r.detail.empty() ? line : line + " (" + r.detail + ")";
}

nlohmann::json toJson(const FileResult& r) {
    nlohmann::json cases = nlohmann::json::array();
    for (const CaseResult& c : r.cases) {
        cases.push_back({{"probe", c.probe},
                         {"mode", c.mode},
                         {"pass", c.pass},
                         {"within", c.within},
                         {"max", c.maxDifference}});
    }
    return {{"file", r.file},       {"verdict", verdictName(r.verdict)},
            {"passed", r.passed()}, {"total", r.cases.size()},
            {"detail", r.detail},   {"seconds", r.seconds},
            {"cases", cases}};
}

FileResult fileResultFromJson(const nlohmann::json& j) {
    FileResult r;
    r.file = j.at("file").get<std::string>();
    const std::string verdict = j.at("verdict").get<std::string>();
    for (const Verdict v :
         {Verdict::Pass, Verdict::Fail, Verdict::Error, Verdict::Timeout, Verdict::Crash}) {
        if (verdict == verdictName(v)) {
            r.verdict = v;
        }
    }
    r.detail = j.at("detail").get<std::string>();
    r.seconds = j.value("seconds", 0.0);
    for (const nlohmann::json& c : j.at("cases")) {
        r.cases.push_back({c.at("probe").get<std::string>(), c.at("mode").get<std::string>(),
                           c.at("pass").get<bool>(), c.at("within").get<double>(),
                           c.at("max").get<int>()});
    }
    return r;
}

} // namespace shadelab::grade
