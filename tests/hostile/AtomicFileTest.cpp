// SPDX-License-Identifier: MIT
// Item 9: a write that is killed part way leaves nothing behind, and the old file untouched;
// and a legal name of 255 bytes can be written, the temporary name being short.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "HostileSupport.h"
#include "io/AtomicFile.h"
#include "io/PngFile.h"

namespace shadelab::hostile {
namespace {

std::vector<std::string> filesIn(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string contentsOf(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// Writes `file` in a child process that dies of `signal` half way through the contents.
void dieWhileWriting(const std::filesystem::path& file, int signal) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        io::writeAtomically(file, "PNG", [&](io::FileSink& sink) {
            const std::string half(100000, 'x');
            sink.write(half.data(), half.size());
            ::raise(signal);
            ::pause(); // a held-back or handled signal must still end the process
            return true;
        });
        ::_exit(0); // only reached if the signal did not end the child
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the child was meant to die of its signal";
    EXPECT_EQ(WTERMSIG(status), signal);
}

TEST(AtomicFile, KilledWhileWritingLeavesNothing) {
    for (int signal : {SIGKILL, SIGTERM, SIGINT}) {
        ScratchDir dir;
        dieWhileWriting(dir.path() / "out.png", signal);
        EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{}) << "signal " << signal;
    }
}

TEST(AtomicFile, KilledWhileWritingKeepsTheOldFile) {
    for (int signal : {SIGKILL, SIGTERM}) {
        ScratchDir dir;
        dir.write("out.png", "the old picture");
        dieWhileWriting(dir.path() / "out.png", signal);
        EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{"out.png"});
        EXPECT_EQ(contentsOf(dir.path() / "out.png"), "the old picture");
    }
}

TEST(AtomicFile, NamesUpToNameMaxCanBeWrittenAndReplaced) {
    ScratchDir dir;
    const std::string name = std::string(251, 'n') + ".png"; // 255 bytes, NAME_MAX
    const io::Image image(2, 2);
    io::writePng(dir.path() / name, image);
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{name});
    io::writeFileAtomically(dir.path() / name, "replaced");
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{name});
    EXPECT_EQ(contentsOf(dir.path() / name), "replaced");
}

TEST(AtomicFile, ANameOverNameMaxIsRefusedInWords) {
    ScratchDir dir;
    try {
        io::writeFileAtomically(dir.path() / (std::string(256, 'n')), "x");
        FAIL() << "written";
    } catch (const io::IoError& e) {
        EXPECT_NE(std::string(e.what()).find(": cannot write: file name too long; "),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(filesIn(dir.path()), std::vector<std::string>{});
}

} // namespace
} // namespace shadelab::hostile
