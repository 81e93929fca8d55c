#pragma once
// Reading an input file that a scene names, safely: only a regular file, never a device, a
// FIFO or a directory (opening a FIFO would hang, /dev/zero would never end), and never more
// than a given size. The reason for a refusal is said in words that are true: "too many levels
// of symbolic links", "file name too long", "is not a regular file (a FIFO)".

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace shadelab::geometry {

class FileReadError : public std::runtime_error {
public:
    enum class Reason { NotFound, NotRegular, SymlinkLoop, NameTooLong, Denied, TooLarge, Other };
    FileReadError(Reason reason, const std::string& text)
        : std::runtime_error(text), reason_(reason) {}
    Reason reason() const { return reason_; }

private:
    Reason reason_;
};

// The whole file. Throws FileReadError whose what() is the reason alone, e.g. "no such file"
// or "is larger than 64 MiB (the limit for this kind of file)"; the caller names the file.
std::string readRegularFile(const std::filesystem::path& file, std::size_t maxBytes);

} // namespace shadelab::geometry
