#include "whole_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/storage/file_error.hpp"

namespace hexforge::storage::detail {

namespace {
std::string errnoText(int error) { return std::generic_category().message(error); }
}  // namespace

std::string readWholeFile(const std::filesystem::path& path, const char* kind) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw FileError(name, 0, "cannot open: " + errnoText(errno));
  struct stat st {};
  std::size_t expected = 1 << 16;
  if (::fstat(fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      ::close(fd);
      throw FileError(name, 0, std::string("is a directory, not a ") + kind + " file");
    }
    // One byte more than the size, so the end of the file is seen without growing.
    if (S_ISREG(st.st_mode)) expected = static_cast<std::size_t>(st.st_size) + 1;
  }
  std::string bytes;
  bytes.reserve(expected);
  kernel::adviseHugePages(bytes.data(), bytes.capacity());
  bytes.resize(expected);
  std::size_t used = 0;
  for (;;) {
    if (used == bytes.size()) bytes.resize(bytes.size() * 2);
    const ssize_t got = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (got > 0) {
      used += static_cast<std::size_t>(got);
    } else if (got == 0) {
      break;
    } else if (errno != EINTR) {
      const int error = errno;
      ::close(fd);
      throw FileError(name, 0, "cannot read: " + errnoText(error));
    }
  }
  ::close(fd);
  bytes.resize(used);
  return bytes;
}

}  // namespace hexforge::storage::detail
