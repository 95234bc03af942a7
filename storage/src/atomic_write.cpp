#include "hexforge/storage/atomic_write.hpp"

#include "hexforge/storage/creatable_path.hpp"
#include "hexforge/storage/protected_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <functional>
#include <string>
#include <system_error>

namespace hexforge::storage {

namespace {

namespace fs = std::filesystem;

std::string errnoText(int error) { return std::generic_category().message(error); }

// Owns the temporary file until it has been renamed, so every early exit removes it.
class TemporaryFile {
 public:
  TemporaryFile() = default;
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!path_.empty()) ::unlink(path_.c_str());
  }

  // Creates a fresh file next to `target`; returns errno on failure. The name is unique
  // per process and call, and O_EXCL guards against anything else using it.
  int create(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    // Hidden and named after the target, so a leftover from a killed process is recognisable.
    const std::string stem =
        '.' + target.filename().string() + ".tmp-" + std::to_string(::getpid());
    for (int attempt = 0; attempt < 100; ++attempt) {
      fs::path candidate = dir / (stem + '-' + std::to_string(counter++));
      // 0666 lets the umask decide, as for any newly created file.
      fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd_ >= 0) {
        path_ = std::move(candidate);
        return 0;
      }
      if (errno != EEXIST) return errno;
    }
    return EEXIST;
  }

  int fd() const { return fd_; }
  const fs::path& path() const { return path_; }

  int closeFile() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc == 0 ? 0 : errno;
  }
  void release() { path_.clear(); }
  int reopen() {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    return fd_ >= 0 ? 0 : errno;
  }

 private:
  int fd_ = -1;
  fs::path path_;
};

int writeAll(int fd, std::string_view content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

// Makes the rename itself durable. Some file systems cannot sync a directory; the data is
// already in place by then, so this is best effort.
void syncDirectory(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

namespace {

// The common path of both entry points: `fill` puts the content into the temporary (open as
// `fd`, named `temporary`) and returns errno or 0; it may close and reopen the file itself.
void replaceAtomically(const fs::path& path, const std::function<int(TemporaryFile&)>& fill) {
  const std::string name = path.string();
  auto fail = [&name](const std::string& what, int error) {
    throw FileError(name, 0, what + ": " + errnoText(error));
  };

  // Renaming over a symbolic link would replace the link by a plain file; users keep links
  // to their models on purpose, so write where the link points.
  fs::path target = path;
  std::error_code ec;
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    target = fs::weakly_canonical(path, ec);
    if (ec) fail("cannot resolve the symbolic link", ec.value());
  }

  requireCreatablePath(target);
  // Whatever name reaches it: never an open project, an input, or any SQLite database.
  if (const auto problem = replacementProblem(target))
    throw FileError(name, 0, target == path ? *problem : "(a link to " + target.string() + ") " + *problem);

  TemporaryFile tmp;
  if (const int error = tmp.create(target)) {
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    fail("cannot write (no temporary file in " + dir.string() + ")", error);
  }
  if (const int error = fill(tmp)) fail("cannot write", error);
  // After filling: a library that recreates the file by name would lose earlier bits.
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
      ::fchmod(tmp.fd(), st.st_mode & 07777) != 0) {
    const int error = errno;
    fail("cannot write (keeping its permissions)", error);
  }
  if (::fsync(tmp.fd()) != 0) {
    const int error = errno;
    fail("cannot write (fsync)", error);
  }
  if (const int error = tmp.closeFile()) fail("cannot write (close)", error);
  if (::rename(tmp.path().c_str(), target.c_str()) != 0) {
    const int error = errno;
    fail("cannot replace", error);
  }
  tmp.release();
  syncDirectory(target);
}

}  // namespace

void writeFileAtomically(const fs::path& path, std::string_view content) {
  replaceAtomically(path, [content](TemporaryFile& tmp) { return writeAll(tmp.fd(), content); });
}

void writeFileAtomicallyWith(const fs::path& path, const std::function<void(const fs::path& temporary)>& write) {
  replaceAtomically(path, [&write](TemporaryFile& tmp) {
    // The library opens the file by name; our descriptor is reopened afterwards for fsync,
    // so the data it wrote reaches the disk before the rename.
    if (const int error = tmp.closeFile()) return error;
    write(tmp.path());
    return tmp.reopen();
  });
}

}  // namespace hexforge::storage
