// SPDX-License-Identifier: MIT
// `shadelab animate` on bad input, on Ctrl+C, and with or without ffmpeg: one line, a non-zero
// exit and no output file; an interrupted run leaves only complete frames.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "RunShadelab.h"
#include "io/PngFile.h"

namespace shadelab::testing {
namespace {

namespace fs = std::filesystem;

struct BadCase {
    std::vector<std::string> args; // after "animate triangle"
    std::string says;              // a part of the one error line
};

TEST(AnimateErrors, EachMistakeIsOneLineAndWritesNothing) {
    const std::vector<BadCase> cases{
        {{"--from", "2", "--to", "1"}, "--to 1 must be later than --from 2"},
        {{"--from", "1", "--to", "1"}, "--to 1 must be later than --from 1"},
        {{"--to", "1", "--fps", "0"}, "--fps 0 is out of range; give frames a second from 0.1"},
        {{"--to", "1", "--fps", "-5"}, "--fps -5 is out of range"},
        {{"--to", "1", "--fps", "1e9", "-o", "f/"}, "--fps 1e9 is out of range"},
        {{"--to", "1", "--fps", "nan"}, "--fps 'nan' is not a number"},
        {{"--to", "1", "--fps", "60", "-o", "x.gif"}, "--fps 60 is too fast for a GIF"},
        {{"--to", "1", "-o", "x.png"}, "-o 'x.png' is neither a folder nor a .gif or .mp4"},
        {{"--to", "1", "-o", "x.avi"}, "write -o frames/ for numbered PNGs"},
        {{"--to", "1000", "--fps", "240", "-o", "f/"}, "makes 240000 frames, more than the 10000"},
        {{"-o", "x.gif"}, "animate needs --to T1"},
        {{"--time", "1", "--to", "2"}, "not --time"},
        {{"--to", "1", "--orbit", "1e9"}, "--orbit 1e9 is out of range"},
        {{"--to", "1", "-o", "missing/x.gif"}, "the directory missing does not exist"},
        {{"--to", "1", "-o", "missing/frames/"}, "the directory missing does not exist"},
        {{"--to", "1", "--sise", "8x8"}, "unknown option --sise; did you mean --size?"},
    };
    for (const BadCase& c : cases) {
        Sandbox sandbox;
        std::vector<std::string> args{"animate", "triangle", "--size", "16x12"};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const RunResult r = sandbox.run(args);
        std::string given;
        for (const std::string& a : c.args) {
            given += a + " ";
        }
        EXPECT_NE(r.exitCode, 0) << given;
        EXPECT_EQ(r.err.rfind("shadelab animate: error: ", 0), 0u) << given << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << given << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << given << r.err;
        EXPECT_EQ(r.out, "") << given;
        EXPECT_EQ(sandbox.files(), std::vector<std::string>{}) << given;
    }
}

TEST(AnimateErrors, AnUnreadableSceneWritesNoFolder) {
    Sandbox sandbox;
    sandbox.write("broken.json", R"({"objects": [{"mesh": "sphere", "material": {"h": -3}}]})");
    const RunResult r = sandbox.run({"animate", "broken.json", "--to", "1", "-o", "frames/"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.rfind("shadelab animate: error: broken.json:1:", 0), 0u) << r.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"broken.json"});
}

TEST(AnimateErrors, AFrameWhoseMatricesAreNotFiniteIsRefusedBeforeAnyIsDrawn) {
    Sandbox sandbox;
    // The eye's distance squared overflows a float: lookAt's view matrix is not finite.
    sandbox.write("far.json", R"({"camera": {"eye": [3e38, 0, 3e38], "target": [0, 0, 0]},
                                  "objects": [{"mesh": "sphere", "material": {}}]})");
    const RunResult r = sandbox.run(
        {"animate", "far.json", "--to", "1", "--orbit", "30", "--size", "16x12", "-o", "f/"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.rfind("shadelab animate: error: far.json: camera: the view matrix is not "
                          "finite",
                          0),
              0u)
        << r.err;
    EXPECT_NE(r.err.find("(frame 0)\n"), std::string::npos) << r.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"far.json"});
}

std::optional<fs::path> ffmpegOnPath() {
    std::string dirs = std::getenv("PATH") ? std::getenv("PATH") : "";
    for (std::size_t start = 0; start <= dirs.size();) {
        const std::size_t colon = std::min(dirs.find(':', start), dirs.size());
        const fs::path candidate = fs::path(dirs.substr(start, colon - start)) / "ffmpeg";
        if (colon > start && ::access(candidate.c_str(), X_OK) == 0) {
            return candidate;
        }
        start = colon + 1;
    }
    return std::nullopt;
}

TEST(AnimateErrors, AnMp4WithoutFfmpegNamesTheFixAndWritesNothing) {
    Sandbox sandbox;
    const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
    ::setenv("PATH", "/nonexistent", 1); // the sandbox's shell is /bin/sh by its full path
    const RunResult r = sandbox.run({"animate", "triangle", "--to", "1", "-o", "spin.mp4"});
    ::setenv("PATH", path.c_str(), 1);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, "shadelab animate: error: spin.mp4: writing an MP4 needs the ffmpeg "
                     "program, which is not on PATH; install it (apt-get install ffmpeg) or "
                     "write -o OUT.gif or -o OUT/\n");
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{});
}

TEST(AnimateErrors, AnMp4ThroughFfmpegHoldsEveryFrame) {
    if (!ffmpegOnPath()) {
        GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg); the MP4 is not tested";
    }
    Sandbox sandbox;
    // An odd size: yuv420p needs even sides, so ffmpeg pads it by a pixel.
    const RunResult r = sandbox.run(
        {"animate", "triangle", "--to", "1", "--fps", "8", "--size", "63x47", "-o", "spin.mp4"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"spin.mp4"});
    const std::string probe = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=codec_name,width,height,nb_read_frames -of csv=p=0 '" +
                              (sandbox.dir() / "spin.mp4").string() + "'";
    const std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(probe.c_str(), "r"), ::pclose);
    ASSERT_TRUE(pipe);
    char line[128] = {};
    ASSERT_NE(std::fgets(line, sizeof line, pipe.get()), nullptr);
    EXPECT_EQ(std::string(line), "h264,64,48,8\n");
}

// Ctrl+C while frames are drawn: exit 130, no GIF, and only complete frames in its folder.
TEST(AnimateErrors, AnInterruptLeavesOnlyCompleteFramesAndNoGif) {
    Sandbox sandbox;
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        if (::chdir(sandbox.dir().c_str()) != 0 ||
            !std::freopen((sandbox.dir().string() + ".err").c_str(), "w", stderr) ||
            !std::freopen("/dev/null", "w", stdout)) {
            ::_exit(99);
        }
        ::execl(SHADELAB_BINARY, SHADELAB_BINARY, "animate", "triangle", "--to", "40", "--fps",
                "25", "--size", "96x72", "-o", "spin.gif", static_cast<char*>(nullptr));
        ::_exit(98);
    }
    const fs::path frames = sandbox.dir() / "spin.gif.frames";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (!fs::exists(frames / "frame-0002.png") && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGINT);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    std::ifstream errFile(sandbox.dir().string() + ".err");
    const std::string err((std::istreambuf_iterator<char>(errFile)),
                          std::istreambuf_iterator<char>());
    fs::remove(sandbox.dir().string() + ".err");
    ASSERT_TRUE(WIFEXITED(status)) << err;
    EXPECT_EQ(WEXITSTATUS(status), 130) << err;
    EXPECT_NE(err.find("shadelab animate: interrupted: "), std::string::npos) << err;
    EXPECT_NE(err.find(" of 1000 frames are complete in spin.gif.frames; run the same command"),
              std::string::npos)
        << err;
    EXPECT_EQ(sandbox.files(), std::vector<std::string>{"spin.gif.frames"});
    // Frames 0, 1, 2, ... and nothing else: each one decodes whole, no temporary file is left.
    int count = 0;
    for (const auto& entry : fs::directory_iterator(frames)) {
        const std::string name = entry.path().filename().string();
        if (name == "animate.txt") {
            continue;
        }
        ASSERT_EQ(name.rfind("frame-", 0), 0u) << name;
        EXPECT_EQ(io::readPng(entry.path()).width(), 96) << name;
        ++count;
    }
    char last[32];
    std::snprintf(last, sizeof last, "frame-%04d.png", count - 1);
    EXPECT_GE(count, 3);
    EXPECT_LT(count, 1000);
    EXPECT_TRUE(fs::exists(frames / last));
}

} // namespace
} // namespace shadelab::testing
