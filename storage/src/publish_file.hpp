#pragma once
// Making a fully written scratch file appear under its final name, for files that are
// built in place by a library (SQLite) rather than from a buffer (atomic_write.hpp).

#include <filesystem>

namespace hexforge::storage {

// The scratch name for `target`: "<target>.part".
std::filesystem::path scratchPathFor(const std::filesystem::path& target);

// Removes a scratch file and the journal/WAL files SQLite may have left beside it.
void removeScratch(const std::filesystem::path& scratch);

// fsyncs `scratch`, renames it to `target` without ever replacing an existing file
// (renameat2 RENAME_NOREPLACE, or link+unlink where that is unsupported), then fsyncs
// the directory. Throws FileError(target, ...) on failure; the scratch file then stays.
void publishFile(const std::filesystem::path& scratch, const std::filesystem::path& target);

// The same, but replacing an existing `target` (rename(2): the path names the old file or
// the new one at every moment). For a replacement the caller has checked and locked.
void publishReplacing(const std::filesystem::path& scratch, const std::filesystem::path& target);

}  // namespace hexforge::storage
