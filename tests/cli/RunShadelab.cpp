// SPDX-License-Identifier: MIT
#include "RunShadelab.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace shadelab::testing {

namespace {

std::string quote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace

Sandbox::Sandbox() {
    std::random_device random;
    dir_ = std::filesystem::temp_directory_path() / ("shadelab-cli-" + std::to_string(random()));
    std::filesystem::create_directories(dir_);
}

Sandbox::~Sandbox() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
}

void Sandbox::write(const std::string& name, const std::string& contents) const {
    std::ofstream(dir_ / name, std::ios::binary) << contents;
}

std::string Sandbox::read(const std::string& name) const {
    return slurp(dir_ / name);
}

std::vector<std::string> Sandbox::files() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

RunResult Sandbox::run(const std::vector<std::string>& args) const {
    // Captured outside the sandbox so they never count as files the command wrote.
    const std::filesystem::path out = dir_.string() + ".stdout", err = dir_.string() + ".stderr";
    // SHADELAB_TEST_BINARY runs the same tests against another build, e.g. the one before a
    // change, to write the goldens of tests/goldens/ from it.
    const char* binary = std::getenv("SHADELAB_TEST_BINARY");
    std::string command =
        "cd " + quote(dir_.string()) + " && " + quote(binary ? binary : SHADELAB_BINARY);
    for (const std::string& a : args) {
        command += " " + quote(a);
    }
    command += " >" + quote(out.string()) + " 2>" + quote(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());
    RunResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = slurp(out);
    result.err = slurp(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return result;
}

} // namespace shadelab::testing
