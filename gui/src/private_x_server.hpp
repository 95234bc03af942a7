#pragma once
// A private Xvfb for one process, for rendering with OpenGL where there is no display.
// -displayfd lets Xvfb pick a free display number itself, so concurrent runs (ctest -j)
// never collide.

#include <string>
#include <sys/types.h>

namespace hexforge::gui {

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
