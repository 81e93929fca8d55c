// SPDX-License-Identifier: MIT
#pragma once
// Writing a file so that it is either the old file untouched or the complete new one, and so
// that nothing else is ever left behind, even when the process is killed while writing.
//
// On Linux the contents go to an unnamed file (O_TMPFILE) in the target's directory, which
// the kernel deletes by itself if the process dies; when it is complete it gets a name with
// linkat, directly the target's name when there is no old file, otherwise a short temporary
// name that rename() then moves over the old file, with SIGINT, SIGTERM, SIGHUP and SIGQUIT
// held back for those two calls. Where O_TMPFILE is not supported, a short named temporary
// file is used and removed on those signals. Temporary names are short (".shadelab-" and six
// characters), so a target name of up to NAME_MAX bytes can be written.

#include <cstddef>
#include <filesystem>
#include <functional>

namespace shadelab::io {

// Where the body writes; write() returns false when the data could not be written.
class FileSink {
public:
    explicit FileSink(int fd) : fd_(fd) {}
    bool write(const void* data, std::size_t size);
    bool ok() const { return ok_; }

private:
    int fd_;
    bool ok_ = true;
};

// Writes `file` from `body`, which returns false when it could not produce the contents.
// Throws IoError (PngFile.h) naming the file, `what` ("PNG") and the reason.
void writeAtomically(const std::filesystem::path& file, const char* what,
                     const std::function<bool(FileSink&)>& body);

// writeAtomically after the checks that give the clearest messages for the common mistakes: a
// directory given as the file, a directory that does not exist. The one way files get written.
void writeChecked(const std::filesystem::path& file, const char* what,
                  const std::function<bool(FileSink&)>& body);

} // namespace shadelab::io
