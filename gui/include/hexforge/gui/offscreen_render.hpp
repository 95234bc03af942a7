#pragma once
// `hexforge render`: a mesh or project drawn to a PNG with the viewport's renderer, with
// no display needed. Qt's offscreen platform cannot create OpenGL contexts here, so
// when DISPLAY is unset a private Xvfb is started for the run (and stopped after);
// with a display the image is rendered into a framebuffer object, never a window.

#include <filesystem>
#include <string>

class QImage;

namespace hexforge::kernel {
class DocumentState;
}

namespace hexforge::gui {

class Camera;
class Scene;
struct RenderStyle;

struct RenderRequest {
  std::filesystem::path input;   // .mesh or .hexf (its head state)
  std::filesystem::path output;  // .png
  std::string view = "iso";
  int width = 800, height = 600;
  bool colorBySj = false;
  int benchmarkFrames = 0;  // > 0: also time this many frames, one JSON line on stdout
};

// Throws std::exception with a one-line message on any failure.
int renderFile(const RenderRequest& request);

// The scene as an image (needs a QGuiApplication; creates its own GL context), with the
// targets of `state` over it when given (each as the viewport shows a target by default).
QImage renderScene(Scene& scene, const Camera& camera, const RenderStyle& style,
                   const kernel::DocumentState* state = nullptr);

// "WxH" → width, height; throws on anything else.
void parseSize(const std::string& text, int& width, int& height);

}  // namespace hexforge::gui
