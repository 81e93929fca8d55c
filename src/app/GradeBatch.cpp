// SPDX-License-Identifier: MIT
// The batch of grading processes (GradeBatch.h): posix_spawn of /proc/self/exe with the hidden
// `__grade-file` command, each in its own process group so that a kill takes all its threads.

#include "app/GradeBatch.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

extern char** environ;

namespace shadelab::app {

// The grading core (grade/, docs/architecture.md) is this command's vocabulary.
using namespace grade;
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
    std::size_t index;
    pid_t pid;
    Clock::time_point start;
    std::filesystem::path result, errors;
};

// A private folder for the processes' results and error output, removed at the end.
class ScratchDir {
public:
    ScratchDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "shadelab-grade-XXXXXX");
        if (!mkdtemp(pattern.data())) {
            throw std::runtime_error("cannot make a temporary folder: " +
                                     std::string(std::strerror(errno)));
        }
        path_ = pattern;
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

pid_t spawnGrader(const BatchPlan& plan, const Running& r) {
    std::vector<std::string> args{"shadelab", "__grade-file", plan.files[r.index]};
    args.insert(args.end(), plan.sharedArgs.begin(), plan.sharedArgs.end());
    args.push_back("--result");
    args.push_back(r.result.string());
    std::vector<char*> argv;
    for (std::string& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, r.errors.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    pid_t pid = -1;
    const int error =
        posix_spawn(&pid, "/proc/self/exe", &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (error != 0) {
        throw std::runtime_error("cannot start a grading process: " +
                                 std::string(std::strerror(error)));
    }
    return pid;
}

std::string lastLine(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line, last;
    while (std::getline(in, line)) {
        if (!line.empty()) {
            last = line;
        }
    }
    return last.size() > 200 ? last.substr(0, 200) + "..." : last;
}

FileResult finished(const BatchPlan& plan, const Running& r, int status, bool timedOut) {
    FileResult out;
    out.file = plan.files[r.index];
    out.seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    if (timedOut) {
        out.verdict = Verdict::Timeout;
        out.detail = "killed after " + std::to_string(static_cast<int>(plan.timeoutSeconds)) + " s";
        return out;
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        std::ifstream in(r.result);
        const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
        if (!j.is_discarded()) {
            try {
                FileResult parsed = fileResultFromJson(j);
                parsed.file = out.file;
                return parsed;
            } catch (const std::exception&) {
                // falls through to CRASH: a process that wrote half a result did not finish
            }
        }
    }
    out.verdict = Verdict::Crash;
    if (WIFSIGNALED(status)) {
        out.detail = "the grading process died of signal " + std::to_string(WTERMSIG(status)) +
                     " (" + strsignal(WTERMSIG(status)) + ")";
    } else {
        out.detail = "the grading process ended with status " +
                     std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
    }
    const std::string said = lastLine(r.errors);
    if (!said.empty()) {
        out.detail += ": " + said;
    }
    return out;
}

} // namespace

std::vector<FileResult> runBatch(const BatchPlan& plan,
                                 const std::function<void(const FileResult&)>& report) {
    const ScratchDir scratch;
    std::vector<FileResult> results(plan.files.size());
    std::vector<bool> done(plan.files.size(), false);
    std::vector<Running> running;
    std::size_t next = 0, reported = 0;
    const auto timeout = std::chrono::duration<double>(plan.timeoutSeconds);
    while (reported < plan.files.size()) {
        while (next < plan.files.size() && static_cast<int>(running.size()) < plan.jobs) {
            Running r{next, -1, Clock::now(), scratch.path() / (std::to_string(next) + ".json"),
                      scratch.path() / (std::to_string(next) + ".err")};
            r.pid = spawnGrader(plan, r);
            running.push_back(r);
            ++next;
        }
        for (auto it = running.begin(); it != running.end();) {
            int status = 0;
            bool timedOut = false;
            pid_t ended = waitpid(it->pid, &status, WNOHANG);
            if (ended == 0 && Clock::now() - it->start > timeout) {
                kill(-it->pid, SIGKILL); // the whole group: the driver's threads too
                ended = waitpid(it->pid, &status, 0);
                timedOut = true;
            }
            if (ended == 0) {
                ++it;
                continue;
            }
            results[it->index] = finished(plan, *it, status, timedOut);
            done[it->index] = true;
            it = running.erase(it);
        }
        while (reported < plan.files.size() && done[reported]) {
            report(results[reported]);
            ++reported;
        }
        if (!running.empty()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
    }
    return results;
}

} // namespace shadelab::app
