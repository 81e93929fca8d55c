// SPDX-License-Identifier: MIT
// Writing a file atomically, leaving nothing behind (see AtomicFile.h).

#include "io/AtomicFile.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <pthread.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "io/PngFile.h"

namespace shadelab::io {
namespace {

constexpr const char* temporaryPrefix = ".shadelab-";
constexpr int cleanedSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

// The named temporary file of the fallback path, for the signal handler to remove: a fixed
// buffer, because a handler may only call async-signal-safe functions such as unlink().
char pendingTemporary[4096];
volatile sig_atomic_t hasPendingTemporary = 0;
struct sigaction previousActions[4];

extern "C" void removeTemporaryAndDie(int signal) {
    if (hasPendingTemporary != 0) {
        ::unlink(pendingTemporary);
    }
    // Die of the same signal, as if no handler had been installed.
    ::signal(signal, SIG_DFL);
    ::raise(signal);
}

// Holds back the signals of cleanedSignals while it lives; a signal that arrives meanwhile is
// delivered when it ends.
class SignalsHeld {
public:
    SignalsHeld() {
        sigset_t set;
        sigemptyset(&set);
        for (int s : cleanedSignals) {
            sigaddset(&set, s);
        }
        pthread_sigmask(SIG_BLOCK, &set, &previous_);
    }
    ~SignalsHeld() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t previous_;
};

struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) {
            ::close(fd);
        }
    }
};

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& why) {
    throw IoError(file.string() + ": cannot write: " + why +
                  "; check the directory's permissions or choose another -o");
}

std::string shortTemporaryName() {
    static std::atomic<unsigned> counter{0};
    char name[32];
    std::snprintf(name, sizeof name, "%s%06u", temporaryPrefix,
                  (static_cast<unsigned>(::getpid()) * 131u + counter++) % 1000000u);
    return name;
}

mode_t currentUmask() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
}

// Gives the unnamed file `fd` the name `name` in `dir`.
bool linkUnnamed(int fd, int dir, const std::string& name) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    if (::linkat(AT_FDCWD, self.c_str(), dir, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        return true;
    }
    if (errno == EEXIST) {
        return false;
    }
    // Without /proc, AT_EMPTY_PATH does the same where the process may use it.
    const int procError = errno;
    if (::linkat(fd, "", dir, name.c_str(), AT_EMPTY_PATH) == 0) {
        return true;
    }
    if (errno != EEXIST) {
        errno = procError;
    }
    return false;
}

// The O_TMPFILE path. Returns false, having written nothing, where the file system does not
// support unnamed files.
bool writeUnnamed(const std::filesystem::path& file, int dir, const char* what,
                  const std::function<bool(FileSink&)>& body) {
    Descriptor out{::openat(dir, ".", O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666)};
    if (out.fd < 0) {
        if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL) {
            return false;
        }
        fail(file, std::strerror(errno));
    }
    FileSink sink(out.fd);
    if (!body(sink) || !sink.ok()) {
        throw IoError(file.string() + ": cannot write the " + what + " (disk full?)");
    }
    const std::string target = file.filename().string();
    const SignalsHeld held;
    if (linkUnnamed(out.fd, dir, target)) {
        return true; // there was no old file: the complete file appears under its name at once
    }
    if (errno != EEXIST) {
        fail(file, std::strerror(errno));
    }
    for (int attempt = 0; attempt < 100; ++attempt) {
        const std::string temporary = shortTemporaryName();
        if (!linkUnnamed(out.fd, dir, temporary)) {
            if (errno == EEXIST) {
                continue;
            }
            fail(file, std::strerror(errno));
        }
        if (::renameat(dir, temporary.c_str(), dir, target.c_str()) != 0) {
            const int error = errno;
            ::unlinkat(dir, temporary.c_str(), 0);
            fail(file, std::strerror(error));
        }
        return true;
    }
    fail(file, "no free temporary name");
}

// The fallback: a short named temporary file, removed on SIGINT, SIGTERM, SIGHUP and SIGQUIT.
void writeNamed(const std::filesystem::path& file, const char* what,
                const std::function<bool(FileSink&)>& body) {
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    std::string pattern = (dir / (std::string(temporaryPrefix) + "XXXXXX")).string();
    if (pattern.size() >= sizeof pendingTemporary) {
        fail(file, "file name too long");
    }
    Descriptor out;
    {
        const SignalsHeld held; // the name and the handler appear together
        out.fd = ::mkostemp(pattern.data(), O_CLOEXEC);
        if (out.fd < 0) {
            fail(file, std::strerror(errno));
        }
        std::memcpy(pendingTemporary, pattern.c_str(), pattern.size() + 1);
        hasPendingTemporary = 1;
        struct sigaction action {};
        action.sa_handler = removeTemporaryAndDie;
        sigemptyset(&action.sa_mask);
        for (std::size_t i = 0; i < 4; ++i) {
            ::sigaction(cleanedSignals[i], &action, &previousActions[i]);
        }
    }
    auto cleanUp = [&](bool remove) {
        const SignalsHeld held;
        if (remove) {
            ::unlink(pattern.c_str());
        }
        hasPendingTemporary = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            ::sigaction(cleanedSignals[i], &previousActions[i], nullptr);
        }
    };
    ::fchmod(out.fd, 0666 & ~currentUmask()); // mkostemp makes it 0600
    FileSink sink(out.fd);
    if (!body(sink) || !sink.ok()) {
        cleanUp(true);
        throw IoError(file.string() + ": cannot write the " + what + " (disk full?)");
    }
    if (::rename(pattern.c_str(), file.c_str()) != 0) {
        const int error = errno;
        cleanUp(true);
        fail(file, std::strerror(error));
    }
    cleanUp(false);
}

} // namespace

bool FileSink::write(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const char*>(data);
    while (ok_ && size > 0) {
        const ssize_t written = ::write(fd_, bytes, size);
        if (written < 0) {
            if (errno == EINTR) {
                continue;
            }
            ok_ = false;
            break;
        }
        bytes += written;
        size -= static_cast<std::size_t>(written);
    }
    return ok_;
}

void writeAtomically(const std::filesystem::path& file, const char* what,
                     const std::function<bool(FileSink&)>& body) {
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    const Descriptor directory{::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
    if (directory.fd < 0) {
        fail(file, std::strerror(errno));
    }
    if (file.filename().string().size() > NAME_MAX) {
        fail(file, "file name too long");
    }
    if (!writeUnnamed(file, directory.fd, what, body)) {
        writeNamed(file, what, body);
    }
}

void writeChecked(const std::filesystem::path& file, const char* what,
                  const std::function<bool(FileSink&)>& body) {
    const std::filesystem::path dir = file.parent_path().empty() ? "." : file.parent_path();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw IoError(file.string() + ": is a directory; give a file name, e.g. " +
                      (file / "out.png").string());
    }
    if (!std::filesystem::is_directory(dir, ec)) {
        throw IoError(file.string() + ": cannot write: the directory " + dir.string() +
                      " does not exist; create it or choose another -o");
    }
    writeAtomically(file, what, body);
}

} // namespace shadelab::io
