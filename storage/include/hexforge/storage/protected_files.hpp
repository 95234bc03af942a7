#pragma once
// Files this process must never replace while it uses them — open projects, the inputs
// of a command — recognised by device and inode, so no path (a symbolic link, a second
// name) can point a writer at them. Every file writer of storage/ asks
// (writeFileAtomically), and also refuses to replace any SQLite database: an export is
// never meant to land on a project.

#include <filesystem>
#include <optional>
#include <string>

namespace hexforge::storage {

class ProtectedFile {
 public:
  // Protects the file `path` names now (nothing if it does not exist).
  explicit ProtectedFile(const std::filesystem::path& path);
  ~ProtectedFile();
  ProtectedFile(const ProtectedFile&) = delete;
  ProtectedFile& operator=(const ProtectedFile&) = delete;

 private:
  unsigned long long device_ = 0, inode_ = 0;
};

// Whether `path` (links followed) names a protected file now.
bool isProtected(const std::filesystem::path& path);

// Why `target` (resolved: links followed) must not be replaced, or nullopt: it is a
// protected file, or an SQLite database.
std::optional<std::string> replacementProblem(const std::filesystem::path& target);

}  // namespace hexforge::storage
