// SPDX-License-Identifier: MIT
#include "app/Ffmpeg.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/Interrupt.h"

extern char** environ;

namespace shadelab::app {
namespace {

namespace fs = std::filesystem;

// ffmpeg reads '%' in an input name as the start of a number's pattern; "%%" is a '%'.
std::string escapePercent(const std::string& text) {
    std::string escaped;
    for (char c : text) {
        escaped += c == '%' ? std::string("%%") : std::string(1, c);
    }
    return escaped;
}

// The last non-empty line of ffmpeg's messages: with -loglevel error, the reason it failed.
std::string lastLine(const std::string& text) {
    std::size_t end = text.find_last_not_of("\r\n ");
    if (end == std::string::npos) {
        return "no message";
    }
    const std::size_t start = text.find_last_of('\n', end);
    return text.substr(start == std::string::npos ? 0 : start + 1,
                       end + 1 - (start == std::string::npos ? 0 : start + 1));
}

// Runs `argv` with stdin from /dev/null and stderr into a pipe; returns the exit status and
// fills `messages`.
int run(const std::vector<std::string>& argv, std::string& messages) {
    int pipeFds[2];
    if (::pipe2(pipeFds, O_CLOEXEC) != 0) {
        throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(errno));
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDERR_FILENO);
    posix_spawn_file_actions_adddup2(&actions, pipeFds[1], STDOUT_FILENO);
    std::vector<char*> args;
    for (const std::string& a : argv) {
        args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    pid_t pid = 0;
    const int spawned =
        ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipeFds[1]);
    if (spawned != 0) {
        ::close(pipeFds[0]);
        throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(spawned));
    }
    char buffer[4096];
    ssize_t n = 0;
    while ((n = ::read(pipeFds[0], buffer, sizeof buffer)) != 0) {
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            break;
        }
        messages.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(pipeFds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return status;
}

} // namespace

std::optional<fs::path> findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::string dirs = path ? path : "";
    std::size_t start = 0;
    while (start <= dirs.size()) {
        const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
        const std::string dir = dirs.substr(start, colon - start);
        if (!dir.empty()) {
            const fs::path candidate = fs::path(dir) / "ffmpeg";
            if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) {
                return candidate;
            }
        }
        start = colon + 1;
    }
    return std::nullopt;
}

void encodeMp4(const fs::path& ffmpeg, const fs::path& frames, int count, double fps,
               const fs::path& output) {
    const fs::path dir = output.parent_path().empty() ? "." : output.parent_path();
    const fs::path temporary = dir / (".shadelab-" + std::to_string(::getpid()) + ".mp4");
    char rate[32];
    std::snprintf(rate, sizeof rate, "%.9g", fps);
    const std::vector<std::string> argv{ffmpeg.string(),
                                        "-nostdin",
                                        "-hide_banner",
                                        "-loglevel",
                                        "error",
                                        "-y",
                                        "-framerate",
                                        rate,
                                        "-start_number",
                                        "0",
                                        "-i",
                                        escapePercent(frames.parent_path().string()) + "/" +
                                            frames.filename().string(),
                                        "-frames:v",
                                        std::to_string(count),
                                        "-vf",
                                        "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                        "-c:v",
                                        "libx264",
                                        "-pix_fmt",
                                        "yuv420p",
                                        "-movflags",
                                        "+faststart",
                                        "-f",
                                        "mp4",
                                        temporary.string()};
    std::string messages;
    removeOnSecondInterrupt(temporary.c_str());
    const int status = run(argv, messages);
    removeOnSecondInterrupt(nullptr);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::error_code ec;
    if (!ok || InterruptScope::requested()) {
        fs::remove(temporary, ec);
        // A Ctrl+C on the terminal reaches ffmpeg too, which then ends early, with a status of
        // 255 or with a file cut short: neither becomes OUT.
        stopIfInterrupted();
        throw std::runtime_error(output.string() + ": ffmpeg failed: " + lastLine(messages));
    }
    fs::rename(temporary, output, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(temporary, ec);
        throw std::runtime_error(output.string() + ": cannot write: " + why);
    }
}

} // namespace shadelab::app
