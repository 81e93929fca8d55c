// SPDX-License-Identifier: MIT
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
    enum class Reason {
        NotFound,
        NotRegular,
        SymlinkLoop,
        NameTooLong,
        Denied,
        TooLarge,
        Outside, // readFileInside: an absolute path, or one that climbs out with ".."
        Symlink, // readFileInside: the path is, or passes through, a symbolic link
        Other
    };
    FileReadError(Reason reason, const std::string& text)
        : std::runtime_error(text), reason_(reason) {}
    Reason reason() const { return reason_; }

private:
    Reason reason_;
};

// The whole file. Throws FileReadError whose what() is the reason alone, e.g. "no such file"
// or "is larger than 64 MiB (the limit for this kind of file)"; the caller names the file.
std::string readRegularFile(const std::filesystem::path& file, std::size_t maxBytes);

// The same for a file that another file names (an OBJ's mtllib, an MTL's map_Kd): `relative`
// must stay inside the folder `root`, so it may not be absolute, climb out with "..", or pass
// through a symbolic link (each folder is opened with O_NOFOLLOW from the one above, so no
// link swapped in while it is read can lead out either).
// `relative` normalised, if it stays inside its folder lexically (not absolute, no leading
// ".." once normalised); else throws FileReadError (Reason::Outside). readFileInside's first
// check, and the rule for a model's files that are compiled into the binary.
std::filesystem::path confinedPath(const std::filesystem::path& relative);

std::string readFileInside(const std::filesystem::path& root, const std::filesystem::path& relative,
                           std::size_t maxBytes);

} // namespace shadelab::geometry
