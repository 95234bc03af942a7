#include "publish_file.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>

#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int error) { return std::generic_category().message(error); }

int syncPath(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd);
  const int error = rc == 0 ? 0 : errno;
  ::close(fd);
  return error;
}

// 0, or errno. EEXIST when the target exists.
int renameNoReplace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return errno;
  // File systems without RENAME_NOREPLACE: link() refuses an existing target as well.
  if (::link(from.c_str(), to.c_str()) != 0) return errno;
  ::unlink(from.c_str());
  return 0;
}

}  // namespace

fs::path scratchPathFor(const fs::path& target) { return fs::path(target.string() + ".part"); }

void removeScratch(const fs::path& scratch) {
  for (const char* suffix : {"", "-journal", "-wal", "-shm"}) ::unlink((scratch.string() + suffix).c_str());
}

namespace {

void publish(const fs::path& scratch, const fs::path& target, bool replace) {
  const std::string name = target.string();
  if (const int error = syncPath(scratch, O_RDONLY)) throw FileError(name, 0, "cannot write (fsync): " + errnoText(error));
  const int error = replace ? (::rename(scratch.c_str(), target.c_str()) == 0 ? 0 : errno) : renameNoReplace(scratch, target);
  if (error) {
    if (error == EEXIST) throw FileError(name, 0, "already exists (it appeared while it was being written)");
    throw FileError(name, 0, "cannot rename " + scratch.filename().string() + " into place: " + errnoText(error));
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // Best effort, as in writeFileAtomically: some file systems cannot sync a directory.
  syncPath(dir, O_RDONLY | O_DIRECTORY);
}

}  // namespace

void publishFile(const fs::path& scratch, const fs::path& target) { publish(scratch, target, false); }

void publishReplacing(const fs::path& scratch, const fs::path& target) { publish(scratch, target, true); }

}  // namespace hexforge::storage
