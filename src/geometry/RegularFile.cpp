// SPDX-License-Identifier: MIT
// Reading an input file safely (see RegularFile.h). POSIX calls rather than std::ifstream:
// the stream cannot say why an open failed, and it opens a FIFO by blocking until a writer
// comes, which may be never.

#include "geometry/RegularFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace shadelab::geometry {
namespace {

using Reason = FileReadError::Reason;

[[noreturn]] void failOpen(int error) {
    switch (error) {
    case ENOENT:
    case ENOTDIR:
        throw FileReadError(Reason::NotFound, "no such file");
    case ELOOP:
        throw FileReadError(Reason::SymlinkLoop, "too many levels of symbolic links");
    case ENAMETOOLONG:
        throw FileReadError(Reason::NameTooLong, "file name too long");
    case EACCES:
    case EPERM:
        throw FileReadError(Reason::Denied, "permission denied");
    default:
        throw FileReadError(Reason::Other, std::strerror(error));
    }
}

const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) {
        return "a directory";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a plain file";
}

std::string sizeText(std::size_t bytes) {
    if (bytes % (1024 * 1024) == 0) {
        return std::to_string(bytes / (1024 * 1024)) + " MiB";
    }
    return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out.
struct Descriptor {
    int fd;
    ~Descriptor() {
        if (fd >= 0) {
            ::close(fd);
        }
    }
};

// O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; the fstat in
// readOpened then refuses it. A regular file reads the same with or without the flag.
constexpr int readFlags = O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY;

std::string readOpened(const Descriptor& in, std::size_t maxBytes);

} // namespace

std::string readRegularFile(const std::filesystem::path& file, std::size_t maxBytes) {
    const Descriptor in{::open(file.c_str(), readFlags)};
    if (in.fd < 0) {
        failOpen(errno);
    }
    return readOpened(in, maxBytes);
}

std::filesystem::path confinedPath(const std::filesystem::path& relative) {
    const std::filesystem::path path = relative.lexically_normal();
    if (relative.empty() || relative.has_root_path()) {
        throw FileReadError(Reason::Outside, "is an absolute path; write it relative to the "
                                             "model's folder");
    }
    if (path.empty() || *path.begin() == "..") {
        throw FileReadError(Reason::Outside, "lies outside the model's folder; keep the model's "
                                             "files in its folder or below");
    }
    return path;
}

std::string readFileInside(const std::filesystem::path& root, const std::filesystem::path& relative,
                           std::size_t maxBytes) {
    const std::filesystem::path path = confinedPath(relative);
    Descriptor folder{
        ::open(root.empty() ? "." : root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
    if (folder.fd < 0) {
        failOpen(errno);
    }
    std::vector<std::filesystem::path> parts(path.begin(), path.end());
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        const int fd =
            ::openat(folder.fd, parts[i].c_str(),
                     (last ? readFlags : O_RDONLY | O_DIRECTORY | O_CLOEXEC) | O_NOFOLLOW);
        if (fd < 0) {
            // O_NOFOLLOW fails with ELOOP on a link (ENOTDIR where a folder was asked for).
            const int error = errno;
            struct stat link {};
            if (error == ELOOP ||
                (error == ENOTDIR &&
                 ::fstatat(folder.fd, parts[i].c_str(), &link, AT_SYMLINK_NOFOLLOW) == 0 &&
                 S_ISLNK(link.st_mode))) {
                throw FileReadError(Reason::Symlink,
                                    "is or passes through a symbolic link, which a model's files "
                                    "may not; copy the file into the model's folder");
            }
            failOpen(error);
        }
        ::close(std::exchange(folder.fd, fd));
    }
    return readOpened(folder, maxBytes);
}

namespace {

std::string readOpened(const Descriptor& in, std::size_t maxBytes) {
    struct stat status {};
    if (::fstat(in.fd, &status) != 0) {
        failOpen(errno);
    }
    if (!S_ISREG(status.st_mode)) {
        throw FileReadError(Reason::NotRegular,
                            std::string("is not a regular file (") + kindOf(status.st_mode) + ")");
    }
    const std::string tooLarge =
        "is larger than " + sizeText(maxBytes) + ", the limit for this kind of file";
    if (static_cast<std::uintmax_t>(status.st_size) > maxBytes) {
        throw FileReadError(Reason::TooLarge, tooLarge);
    }
    std::string contents(static_cast<std::size_t>(status.st_size), '\0');
    std::size_t done = 0;
    // The size may change while reading; reading stops at the cap whatever the file does.
    for (;;) {
        if (done == contents.size()) {
            if (contents.size() > maxBytes) {
                throw FileReadError(Reason::TooLarge, tooLarge);
            }
            contents.resize(std::min(maxBytes + 1, contents.size() + 65536));
            if (done == contents.size()) {
                break;
            }
        }
        const ssize_t got = ::read(in.fd, contents.data() + done, contents.size() - done);
        if (got < 0) {
            if (errno == EINTR || errno == EAGAIN) {
                continue;
            }
            throw FileReadError(Reason::Other, std::string("read error: ") + std::strerror(errno));
        }
        if (got == 0) {
            break;
        }
        done += static_cast<std::size_t>(got);
    }
    if (done > maxBytes) {
        throw FileReadError(Reason::TooLarge, tooLarge);
    }
    contents.resize(done);
    return contents;
}

} // namespace

} // namespace shadelab::geometry
