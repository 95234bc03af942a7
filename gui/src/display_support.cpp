#include "display_support.hpp"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hexforge::gui {

void ensureRuntimeDir() {
  if (const char* d = std::getenv("XDG_RUNTIME_DIR"); d && *d) return;
  const std::string dir = "/tmp/hexforge-runtime-" + std::to_string(::getuid());
  ::mkdir(dir.c_str(), 0700);
  struct stat st{};
  if (::stat(dir.c_str(), &st) == 0 && st.st_uid == ::getuid() && (st.st_mode & 0777) == 0700)
    ::setenv("XDG_RUNTIME_DIR", dir.c_str(), 1);
}

void PrivateXServer::start() {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("cannot start Xvfb: pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("cannot start Xvfb: fork failed");
  if (pid_ == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_RDWR);
    if (null >= 0) {
      ::dup2(null, 0);
      ::dup2(null, 1);
      ::dup2(null, 2);
    }
    const std::string fd = std::to_string(fds[1]);
    ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-nolisten", "tcp", "-screen", "0", "1920x1200x24",
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string number;
  char c;
  while (true) {
    const ssize_t n = ::read(fds[0], &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0 || c == '\n') break;
    number += c;
  }
  ::close(fds[0]);
  if (number.empty()) {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    throw std::runtime_error("no display and no usable Xvfb (install the Debian package 'xvfb')");
  }
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
}

PrivateXServer::~PrivateXServer() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

}  // namespace hexforge::gui
