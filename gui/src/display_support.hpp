#pragma once
// What a Qt program needs around it to use OpenGL anywhere: a private runtime folder,
// and a private Xvfb for one process, for rendering with OpenGL where there is no display.
// -displayfd lets Xvfb pick a free display number itself, so concurrent runs (ctest -j)
// never collide.

#include <string>
#include <sys/types.h>

namespace hexforge::gui {

// Qt wants a private XDG_RUNTIME_DIR and warns on stderr without one; runs from scripts
// or CI often have none. Sets one (/tmp/hexforge-runtime-UID, 0700) when unset.
void ensureRuntimeDir();

class PrivateXServer {
 public:
  PrivateXServer() = default;
  ~PrivateXServer();
  PrivateXServer(const PrivateXServer&) = delete;
  PrivateXServer& operator=(const PrivateXServer&) = delete;

  // Starts Xvfb and sets DISPLAY; throws with the reason when it cannot.
  void start();

 private:
  pid_t pid_ = -1;
};

}  // namespace hexforge::gui
