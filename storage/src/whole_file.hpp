#pragma once
// Private to storage/: a whole file read into memory for the text and binary mesh readers
// (Gmsh, Abaqus), which parse from a string_view so that fuzzers can call them directly.

#include <filesystem>
#include <string>

namespace hexforge::storage::detail {

// The file's bytes. FileError(path, 0, "cannot open: …" / "is a directory, not a `kind`
// file" / "cannot read: …") on I/O problems. Reads to the end rather than trusting the
// size from stat: the file may be growing or a pipe.
std::string readWholeFile(const std::filesystem::path& path, const char* kind);

}  // namespace hexforge::storage::detail
