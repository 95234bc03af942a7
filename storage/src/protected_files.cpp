#include "hexforge/storage/protected_files.hpp"

#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <map>
#include <mutex>

namespace hexforge::storage {

namespace {

using Key = std::pair<unsigned long long, unsigned long long>;

std::mutex& mutex() {
  static std::mutex m;
  return m;
}
std::map<Key, int>& registry() {
  static std::map<Key, int> files;  // counted: a file may be protected twice
  return files;
}

bool keyOf(const std::filesystem::path& path, Key& key) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  key = {static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino)};
  return true;
}

}  // namespace

ProtectedFile::ProtectedFile(const std::filesystem::path& path) {
  Key key;
  if (!keyOf(path, key)) return;
  device_ = key.first, inode_ = key.second;
  const std::lock_guard lock(mutex());
  ++registry()[key];
}

ProtectedFile::~ProtectedFile() {
  if (inode_ == 0) return;
  const std::lock_guard lock(mutex());
  auto it = registry().find({device_, inode_});
  if (it != registry().end() && --it->second == 0) registry().erase(it);
}

bool isProtected(const std::filesystem::path& path) {
  Key key;
  if (!keyOf(path, key)) return false;
  const std::lock_guard lock(mutex());
  return registry().count(key) != 0;
}

std::optional<std::string> replacementProblem(const std::filesystem::path& target) {
  if (isProtected(target)) return "is a file this command is using (an open project or an input); refusing to replace it";
  Key key;
  if (!keyOf(target, key)) return std::nullopt;  // nothing there to lose
  char header[16] = {};
  std::ifstream in(target, std::ios::binary);
  if (in.read(header, sizeof header) && std::memcmp(header, "SQLite format 3", 16) == 0)
    return "is an SQLite database (a Hexforge project?); refusing to replace it with another kind of file";
  return std::nullopt;
}

}  // namespace hexforge::storage
