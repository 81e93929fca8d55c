// SPDX-License-Identifier: MIT
// shadelab grade FILE... --against MODEL [--values JSON] [--json OUT] [-o DIR] [--timeout S]
//                [--jobs N]
// and the hidden `__grade-file`, which grades one file in a process of its own for the batch.
// docs/exercises.md is the teacher's guide; the command's behaviour is written there.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/Commands.h"
#include "app/GradeBatch.h"
#include "app/GradeValues.h"
#include "app/Progress.h"
#include "cli/Arguments.h"
#include "grade/GradeCandidate.h"
#include "grade/GradeFile.h"
#include "io/PngFile.h"
#include "lighting/Registry.h"
#include "platform/HeadlessContext.h"

namespace shadelab::app {

// The grading core (grade/, docs/architecture.md) is this command's vocabulary.
using namespace grade;
namespace {

const char* gradeHelp =
    "usage: shadelab grade FILE... --against MODEL [--values JSON] [--json OUT] [-o DIR]\n"
    "                      [--timeout S] [--jobs N]\n"
    "\n"
    "Holds each model file (.brdf) to the CPU reference of the built-in MODEL on the probe\n"
    "scenes, each in flat, gouraud and phong shading, and names the classic mistake a failing\n"
    "file matches (docs/exercises.md).\n"
    "\n"
    "  FILE...        model files; builtin:NAME grades a built-in model (to check the grader)\n"
    "  --against M    the built-in model the files must match (see shadelab models)\n"
    "  --values JSON  MODEL's parameters for both sides, e.g. '{\"h\": 40}'; default: MODEL's\n"
    "                 defaults\n"
    "  --json OUT     write every file's cases and verdict to OUT\n"
    "  -o DIR         write each failing case's picture, reference and difference (8x) there\n"
    "  --timeout S    seconds a file may take before it is killed (TIMEOUT); default 30\n"
    "  --jobs N       files graded at once, each in its own process; default: the cores\n"
    "\n"
    "A case passes when >= 99.5% of its interior pixels are within 2/255 and none is over\n"
    "8/255. Exit status: 0 when every file passes, 1 when any does not, 2 for a usage error.\n";

struct GradeSetup {
    lighting::ModelId against = 0;
    std::string values;
    GradeRequest request;
};

GradeSetup parseSetup(const cli::Arguments& parsed) {
    const auto against = parsed.value("--against");
    if (!against) {
        throw cli::UsageError("grade: --against MODEL is required, e.g. --against phong");
    }
    std::vector<std::string> names;
    for (const lighting::ModelInfo& m : lighting::models()) {
        names.emplace_back(m.name);
    }
    const auto id = lighting::findModel(cli::choice(*against, "--against", names));
    GradeSetup setup;
    setup.against = *id;
    setup.values = parsed.value("--values").value_or("");
    setup.request.against = *id;
    setup.request.values = gradeValues(*id, setup.values);
    if (const auto dir = parsed.value("--output")) {
        setup.request.pictures = std::filesystem::path(*dir);
    }
    return setup;
}

// SHADELAB_GRADE_PROBES=a,b: only those probes, for the project's quick tests
// (docs/exercises.md); the command's default is every probe.
std::vector<const Probe*> chosenProbes() {
    std::vector<const Probe*> chosen;
    const char* only = std::getenv("SHADELAB_GRADE_PROBES");
    for (const Probe& p : probes()) {
        if (!only || std::strlen(only) == 0 ||
            ("," + std::string(only) + ",").find("," + std::string(p.name) + ",") !=
                std::string::npos) {
            chosen.push_back(&p);
        }
    }
    if (chosen.empty()) {
        throw cli::UsageError("SHADELAB_GRADE_PROBES names no probe");
    }
    return chosen;
}

int defaultJobs() {
    const unsigned cores = std::thread::hardware_concurrency();
    return cores == 0 ? 1 : static_cast<int>(cores);
}

} // namespace

int gradeCommand(const Args& args) {
    const cli::Arguments parsed("grade", args,
                                {{"--against", ""},
                                 {"--values", ""},
                                 {"--json", ""},
                                 {"--output", "-o"},
                                 {"--timeout", ""},
                                 {"--jobs", ""}},
                                100000);
    if (parsed.wantsHelp()) {
        std::fputs(gradeHelp, stdout);
        return 0;
    }
    if (parsed.positionals().empty()) {
        throw cli::UsageError("grade: give at least one FILE to grade (see shadelab grade --help)");
    }
    const GradeSetup setup = parseSetup(parsed);
    chosenProbes();
    BatchPlan plan;
    plan.files = parsed.positionals();
    plan.timeoutSeconds =
        parsed.has("--timeout") ? cli::parseNumber(*parsed.value("--timeout"), "--timeout") : 30.0;
    if (!(plan.timeoutSeconds > 0.0)) {
        throw cli::UsageError("--timeout must be > 0 seconds, got " + *parsed.value("--timeout"));
    }
    plan.jobs = parsed.has("--jobs")
                    ? cli::parseWholeNumber(*parsed.value("--jobs"), "--jobs", 1, 256)
                    : defaultJobs();
    plan.sharedArgs = {"--against", std::string(lighting::model(setup.against).name)};
    if (!setup.values.empty()) {
        plan.sharedArgs.insert(plan.sharedArgs.end(), {"--values", setup.values});
    }
    if (setup.request.pictures) {
        std::filesystem::create_directories(*setup.request.pictures);
        plan.sharedArgs.insert(plan.sharedArgs.end(),
                               {"-o", std::filesystem::absolute(*setup.request.pictures)});
    }
    const int total = static_cast<int>(plan.files.size());
    int done = 0;
    Progress progress("grade", total, true);
    const std::vector<FileResult> results = runBatch(plan, [&](const FileResult& r) {
        for (const CaseResult& c : r.cases) {
            std::printf("%s: %s\n", r.file.c_str(), caseLine(c).c_str() + 2);
        }
        std::printf("%s\n", verdictLine(r).c_str());
        std::fflush(stdout);
        progress.update(++done, 0);
    });
    bool allPass = true;
    nlohmann::json files = nlohmann::json::array();
    for (const FileResult& r : results) {
        allPass = allPass && r.verdict == Verdict::Pass;
        files.push_back(toJson(r));
    }
    if (const auto out = parsed.value("--json")) {
        const nlohmann::json report{{"against", lighting::model(setup.against).name},
                                    {"values", setup.values.empty()
                                                   ? nlohmann::json::object()
                                                   : nlohmann::json::parse(setup.values)},
                                    {"files", files}};
        io::writeFileAtomically(*out, report.dump(2) + "\n");
    }
    return allPass ? 0 : 1;
}

int gradeFileCommand(const Args& args) {
    const cli::Arguments parsed(
        "grade", args, {{"--against", ""}, {"--values", ""}, {"--output", "-o"}, {"--result", ""}},
        1);
    GradeSetup setup = parseSetup(parsed);
    setup.request.probes = chosenProbes();
    const std::string file = parsed.positionals().at(0);
    FileResult result;
    result.file = file;
    if (const char* crash = std::getenv("SHADELAB_GRADE_CRASH_ON");
        crash && *crash && file.find(crash) != std::string::npos) {
        std::abort(); // the test hook of docs/exercises.md: a grading process that dies
    }
    if (const char* hang = std::getenv("SHADELAB_GRADE_HANG_ON");
        hang && *hang && file.find(hang) != std::string::npos) {
        for (;;) {
            pause(); // the other hook: a grading process that never finishes
        }
    }
    try {
        platform::HeadlessContext context;
        render::Renderer renderer;
        const Candidate candidate = loadCandidate(file, setup.request);
        result = gradeCandidate(renderer, candidate, setup.request, file);
    } catch (const std::exception& e) {
        result.verdict = Verdict::Error;
        result.cases.clear();
        result.detail = e.what();
    }
    io::writeFileAtomically(*parsed.value("--result"), toJson(result).dump() + "\n");
    return 0;
}

} // namespace shadelab::app
