#pragma once
// Draws the document's targets over the mesh: semi-transparent triangles in model
// coordinates (placement applied), each target in its own colour and opacity. A
// transparent pass: drawn after the opaque mesh, depth-tested against it, without depth
// writes (so targets behind targets still show), blended, both sides lit alike. Each
// target has its own GPU buffers, rebuilt only when its triangles or its placement
// change (TargetBufferBook): mesh edits never touch them. Needs a current context.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>

#include <QOpenGLExtraFunctions>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/target_display.hpp"
#include "hexforge/gui/target_geometry.hpp"

class QOpenGLShaderProgram;

namespace hexforge::kernel {
class DocumentState;
}

namespace hexforge::gui {

class TargetRenderer : protected QOpenGLExtraFunctions {
 public:
  TargetRenderer();
  ~TargetRenderer();
  void initialize();  // once, with the context current
  void release();     // before the context goes away
  // Brings the buffers in line with the state's targets (O(targets) when none changed).
  void sync(const kernel::DocumentState& state);
  using Looks = std::function<TargetLook(std::uint32_t target)>;
  void render(const Camera& camera, const Looks& looks);
  std::size_t builds() const { return builds_; }  // target buffers built so far (tests)

 private:
  struct Buffers {
    unsigned vao = 0, vbo = 0, ibo = 0;
    std::size_t indices = 0;
  };
  void drop(Buffers& b);

  std::unique_ptr<QOpenGLShaderProgram> program_;
  TargetBufferBook book_;
  std::map<std::uint32_t, Buffers> buffers_;  // by target id
  std::size_t builds_ = 0;
  bool initialized_ = false;
};

}  // namespace hexforge::gui
