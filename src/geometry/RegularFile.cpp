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

} // namespace

std::string readRegularFile(const std::filesystem::path& file, std::size_t maxBytes) {
    // O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; the fstat
    // below then refuses it. A regular file reads the same with or without the flag.
    const Descriptor in{::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (in.fd < 0) {
        failOpen(errno);
    }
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

} // namespace shadelab::geometry
