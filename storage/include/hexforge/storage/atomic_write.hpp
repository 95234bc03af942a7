#pragma once
#include <filesystem>
#include <string_view>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

// Replaces `path` with `content` so that the path always holds either the old file or the
// whole new one, even across a crash: writes a temporary file in the same directory, fsyncs
// it, renames it over the target and fsyncs the directory. A symbolic link is followed and
// the file it points to is replaced; an existing target's permission bits are kept.
// Throws FileError(path, 0, "cannot write: <reason>") and removes the temporary on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

}  // namespace hexforge::storage
