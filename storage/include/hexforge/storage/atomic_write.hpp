#pragma once
#include <filesystem>
#include <functional>
#include <string_view>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

// Replaces `path` with `content` so that the path always holds either the old file or the
// whole new one, even across a crash: writes a temporary file in the same directory, fsyncs
// it, renames it over the target and fsyncs the directory. A symbolic link is followed and
// the file it points to is replaced; an existing target's permission bits are kept.
// Throws FileError(path, 0, "cannot write: <reason>") and removes the temporary on failure.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// The same for writers whose library creates the file from a name (Exodus/NetCDF): calls
// `write(temporary)` with the name of a fresh empty file in the target's directory, which
// it may replace (clobber) and fill; then fsyncs it and renames it over `path`. An
// exception from `write` propagates after the temporary is removed; the target is untouched.
void writeFileAtomicallyWith(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path& temporary)>& write);

}  // namespace hexforge::storage
