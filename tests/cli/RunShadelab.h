// SPDX-License-Identifier: MIT
#pragma once
// Runs the shadelab binary in a fresh temporary directory and captures what a user would see.

#include <filesystem>
#include <string>
#include <vector>

namespace shadelab::testing {

struct RunResult {
    int exitCode = -1;
    std::string out;
    std::string err;
};

class Sandbox {
public:
    Sandbox();
    ~Sandbox();
    Sandbox(const Sandbox&) = delete;
    Sandbox& operator=(const Sandbox&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    void write(const std::string& name, const std::string& contents) const;
    std::string read(const std::string& name) const;
    // Every file in the directory, for "nothing was written" checks.
    std::vector<std::string> files() const;

    // Runs `shadelab ARGS...` with the sandbox as working directory.
    RunResult run(const std::vector<std::string>& args) const;

private:
    std::filesystem::path dir_;
};

} // namespace shadelab::testing
