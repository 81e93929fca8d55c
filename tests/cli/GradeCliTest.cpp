// SPDX-License-Identifier: MIT
// `shadelab grade` and `shadelab exercise` as docs/exercises.md says: each mistake of the
// catalogue, written as a student writes it in a model file (tests/data/grade/), is named; a
// right file is never blamed; TIMEOUT, CRASH and ERROR verdicts; exit 0, 1 and 2. The grading
// itself holds each picture to the CPU reference by the project's bounds (2/255, 8/255).
//
// To keep the tests quick they grade on three probes (SHADELAB_GRADE_PROBES), nine cases a
// file; the command's default is every probe. The three are where every mistake of the
// catalogue that a model file can make shows: Test 2's light behind the sphere, two
// attenuated coloured lights with a dark side between them, and a grazing light seen from its
// own side, where reflect(L, N)'s wrong highlight lies.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "RunShadelab.h"

namespace shadelab::testing {
namespace {

const char* quickProbes = "light-behind,two-lights,grazing-plane";

std::string dataFile(const std::string& name) {
    std::ifstream in(std::string(SHADELAB_GRADE_DATA) + "/" + name);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_FALSE(text.str().empty()) << name;
    return text.str();
}

// The verdict line of each file: "FILE: VERDICT ...".
std::map<std::string, std::string> verdicts(const std::string& out) {
    std::map<std::string, std::string> found;
    std::istringstream lines(out);
    std::string line;
    while (std::getline(lines, line)) {
        const std::size_t colon = line.find(": ");
        if (colon == std::string::npos) {
            continue;
        }
        const std::string rest = line.substr(colon + 2);
        for (const char* v : {"PASS", "FAIL", "ERROR", "TIMEOUT", "CRASH"}) {
            if (rest.rfind(v, 0) == 0) {
                found[line.substr(0, colon)] = rest;
            }
        }
    }
    return found;
}

class GradeCli : public ::testing::Test {
protected:
    void SetUp() override { setenv("SHADELAB_GRADE_PROBES", quickProbes, 1); }
    void TearDown() override {
        unsetenv("SHADELAB_GRADE_PROBES");
        unsetenv("SHADELAB_GRADE_CRASH_ON");
        unsetenv("SHADELAB_GRADE_HANG_ON");
    }
    // Copies the data files into the sandbox and grades them in one batch.
    RunResult grade(const std::vector<std::string>& files, const std::string& against,
                    std::vector<std::string> extra = {}) {
        std::vector<std::string> args{"grade"};
        for (const std::string& f : files) {
            if (f.rfind("builtin:", 0) != 0 && !std::filesystem::exists(sandbox.dir() / f)) {
                sandbox.write(f, dataFile(f));
            }
            args.push_back(f);
        }
        args.insert(args.end(), {"--against", against, "--jobs", "2"});
        args.insert(args.end(), extra.begin(), extra.end());
        return sandbox.run(args);
    }
    Sandbox sandbox;
};

struct Named {
    const char* file;
    const char* against;
    const char* mistake; // the start of the name the verdict must give
    // Another mistake that draws the same pictures on the probes, named beside it: in Blinn
    // with h = 32, H = normalize(L - V) is so far from N wherever the eye sees the surface that
    // the highlight vanishes, as if it were left out.
    const char* alike = nullptr;
};

TEST_F(GradeCli, EachMistakeWrittenAsAStudentWouldIsNamedAndRightFilesPass) {
    const std::vector<Named> phong{
        {"phong-no-guard.brdf", "phong", "specular without the facing guard"},
        {"phong-reflect-l.brdf", "phong", "R = reflect(L, N) instead of reflect(-L, N)"},
        {"phong-eye-to-point.brdf", "phong", "R = reflect(L, N) instead of reflect(-L, N) (or V"},
        {"phong-half-vector.brdf", "phong", "Blinn's N.H with Phong's exponent"},
        {"phong-no-clamp.brdf", "phong", "the clamp x+ missing"},
    };
    const std::vector<Named> blinn{
        {"blinn-no-guard.brdf", "blinn", "specular without the facing guard"},
        {"blinn-h-unnormalised.brdf", "blinn", "H not normalised"},
        {"blinn-eye-to-point.brdf", "blinn", "the highlight missing: the diffuse term alone",
         "V pointing from the eye to the point"},
        {"blinn-mirror-vector.brdf", "blinn", "Phong's R.V where Blinn's N.H is asked"},
        {"blinn-no-clamp.brdf", "blinn", "the clamp x+ missing"},
    };
    const std::vector<Named> others{
        {"lambert-no-clamp.brdf", "lambert", "the clamp x+ missing"},
        {"cook-torrance-fresnel-nv.brdf", "cook-torrance", "Fresnel of N.V instead of V.H"},
    };
    for (const auto& [group, right] :
         {std::pair{phong, "phong-right.brdf"}, std::pair{blinn, "blinn-right.brdf"},
          std::pair{others, ""}}) {
        std::vector<std::string> files;
        for (const Named& n : group) {
            files.push_back(n.file);
        }
        if (*right) {
            files.push_back(right);
        }
        const RunResult r = grade(files, group.front().against);
        EXPECT_EQ(r.exitCode, 1) << r.err;
        auto found = verdicts(r.out);
        for (const Named& n : group) {
            if (std::string(n.against) != group.front().against) {
                continue;
            }
            ASSERT_TRUE(found.count(n.file)) << n.file << "\n" << r.out;
            EXPECT_EQ(found.at(n.file).rfind("FAIL", 0), 0u) << found.at(n.file);
            EXPECT_NE(found.at(n.file).find("; it matches the mistake \"" + std::string(n.mistake)),
                      std::string::npos)
                << n.file << ": " << found.at(n.file);
            if (n.alike) {
                EXPECT_NE(found.at(n.file).find("\" or \"" + std::string(n.alike) + "\""),
                          std::string::npos)
                    << found.at(n.file);
            } else {
                EXPECT_EQ(found.at(n.file).find("\" or \""), std::string::npos)
                    << "one mistake only: " << found.at(n.file);
            }
        }
        if (*right) {
            ASSERT_TRUE(found.count(right)) << r.out;
            EXPECT_EQ(found.at(right), "PASS 9/9") << r.out;
        }
    }
    // The Cook-Torrance mistake is graded against its own model.
    const RunResult ct =
        grade({"cook-torrance-fresnel-nv.brdf", "cook-torrance-right.brdf"}, "cook-torrance");
    auto found = verdicts(ct.out);
    EXPECT_EQ(found["cook-torrance-right.brdf"], "PASS 9/9") << ct.out << ct.err;
    EXPECT_NE(found["cook-torrance-fresnel-nv.brdf"].find("Fresnel of N.V instead of V.H"),
              std::string::npos)
        << ct.out;
    const RunResult lambert = grade({"lambert-right.brdf"}, "lambert");
    EXPECT_EQ(lambert.exitCode, 0) << lambert.out << lambert.err;
    EXPECT_EQ(verdicts(lambert.out)["lambert-right.brdf"], "PASS 9/9") << lambert.out;
}

TEST_F(GradeCli, BuiltinModelsCheckTheGraderItself) {
    const RunResult r = grade({"builtin:phong"}, "phong");
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_EQ(verdicts(r.out)["builtin:phong"], "PASS 9/9") << r.out;
    const RunResult wrong = grade({"builtin:blinn"}, "phong");
    EXPECT_EQ(wrong.exitCode, 1);
    EXPECT_NE(verdicts(wrong.out)["builtin:blinn"].find("Blinn's N.H with Phong's exponent"),
              std::string::npos)
        << wrong.out;
}

TEST_F(GradeCli, TimeoutCrashAndErrorAreVerdictsAndTheBatchFinishes) {
    // The hooks of docs/exercises.md: a process that dies, one that never finishes. A file's
    // own endless loop does not hang: llvmpipe cuts a loop off after 65535 iterations, so it
    // is drawn, and fails.
    setenv("SHADELAB_GRADE_CRASH_ON", "crash-me", 1);
    setenv("SHADELAB_GRADE_HANG_ON", "hang-me", 1);
    sandbox.write("hang-me.brdf", dataFile("phong-right.brdf"));
    const RunResult r = grade({"endless-loop.brdf", "crash-me.brdf", "compile-error.brdf",
                               "phong-right.brdf", "hang-me.brdf"},
                              "phong", {"--timeout", "15"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    auto found = verdicts(r.out);
    EXPECT_EQ(found["hang-me.brdf"], "TIMEOUT (killed after 15 s)") << r.out;
    EXPECT_EQ(found["endless-loop.brdf"].rfind("FAIL 0/9", 0), 0u) << r.out;
    EXPECT_EQ(found["crash-me.brdf"].rfind("CRASH (the grading process died of signal 6", 0), 0u)
        << r.out;
    EXPECT_EQ(found["compile-error.brdf"].rfind("ERROR compile-error.brdf:13:", 0), 0u) << r.out;
    EXPECT_EQ(found["phong-right.brdf"], "PASS 9/9") << r.out;
}

TEST_F(GradeCli, PicturesAndJsonOfTheFailingCases) {
    const RunResult r = grade({"phong-no-guard.brdf", "phong-right.brdf"}, "phong",
                              {"-o", "pictures", "--json", "report.json"});
    EXPECT_EQ(r.exitCode, 1) << r.err;
    const std::string json = sandbox.read("report.json");
    EXPECT_NE(json.find("\"verdict\": \"PASS\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"verdict\": \"FAIL\""), std::string::npos) << json;
    // Test 2 fails in every mode without the guard: each case's three pictures.
    for (const char* mode : {"flat", "gouraud", "phong"}) {
        for (const char* suffix : {".png", "-reference.png", "-difference.png"}) {
            const std::string name =
                std::string("pictures/phong-no-guard.brdf/light-behind-") + mode + suffix;
            EXPECT_TRUE(std::filesystem::exists(sandbox.dir() / name)) << name;
        }
    }
    EXPECT_FALSE(std::filesystem::exists(sandbox.dir() / "pictures/phong-right.brdf"));
}

TEST_F(GradeCli, UsageErrorsAreOneLineAndExitTwo) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"grade", "builtin:phong"},
          {"grade", "--against", "phong"},
          {"grade", "builtin:phong", "--against", "phongg"},
          {"grade", "builtin:phong", "--against", "phong", "--values", "{\"hh\": 4}"},
          {"grade", "builtin:phong", "--against", "phong", "--values", "{\"h\": -4}"},
          {"grade", "builtin:phong", "--against", "phong", "--jobs", "0"},
          {"grade", "builtin:phong", "--against", "phong", "--timeout", "0"}}) {
        const RunResult r = sandbox.run(args);
        EXPECT_EQ(r.exitCode, 2) << args.back() << ": " << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    const RunResult typo =
        sandbox.run({"grade", "builtin:phong", "--against", "phong", "--values", "{\"hh\": 4}"});
    EXPECT_NE(typo.err.find("did you mean 'h'?"), std::string::npos) << typo.err;
}

TEST_F(GradeCli, AnUntouchedStarterFailsClearlyAndARightAnswerPasses) {
    for (const char* model : {"phong", "blinn", "lambert"}) {
        const std::string file = std::string(model) + "-starter.brdf";
        const RunResult made = sandbox.run({"exercise", model, "-o", file});
        ASSERT_EQ(made.exitCode, 0) << made.err;
        const RunResult untouched = sandbox.run({"grade", file, "--against", model});
        EXPECT_EQ(untouched.exitCode, 1) << untouched.err;
        // Test 2's cases pass: with the light behind, only the ambient term is right anyway.
        const std::string verdict = verdicts(untouched.out)[file];
        EXPECT_EQ(verdict.rfind("FAIL 3/9; it matches the mistake \"no light at all: lighting() "
                                "returns vec3(0.0), as the untouched starter does\"",
                                0),
                  0u)
            << untouched.out;
        // The right answer: the starter with lighting()'s body written, nothing else changed.
        std::string text = sandbox.read(file);
        const std::string todo = "    return vec3(0.0);\n}\n::end shader";
        ASSERT_NE(text.rfind(todo), std::string::npos) << text;
        const std::string right = dataFile(std::string(model) + "-right.brdf");
        const std::size_t body = right.find("vec3 lighting(");
        text.replace(text.find("vec3 lighting("), std::string::npos, right.substr(body));
        sandbox.write(file, text);
        const RunResult answered = sandbox.run({"grade", file, "--against", model});
        EXPECT_EQ(answered.exitCode, 0) << answered.out << answered.err;
        EXPECT_EQ(verdicts(answered.out)[file], "PASS 9/9") << answered.out;
    }
}

TEST_F(GradeCli, EveryModelHasAStarterAndNoneOverwritesAFile) {
    for (const char* model : {"constant", "lambert", "phong", "blinn", "cook-torrance", "strauss",
                              "ward", "ashikhmin-shirley"}) {
        const RunResult r = sandbox.run({"exercise", model});
        EXPECT_EQ(r.exitCode, 0) << r.err;
        EXPECT_EQ(r.out.rfind("analytic\n", 0), 0u) << r.out;
        EXPECT_NE(r.out.find("vec3 lighting(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)"),
                  std::string::npos);
        EXPECT_NE(r.out.find("return vec3(0.0);"), std::string::npos);
        EXPECT_NE(r.out.find("TODO"), std::string::npos);
    }
    sandbox.write("mine.brdf", "a student's work");
    const RunResult r = sandbox.run({"exercise", "phong", "-o", "mine.brdf"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(sandbox.read("mine.brdf"), "a student's work");
}

} // namespace
} // namespace shadelab::testing
