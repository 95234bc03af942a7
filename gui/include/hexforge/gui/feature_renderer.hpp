#pragma once
// Draws the shown targets' sharp feature curves as lines over the model, each curve in its
// own colour (FeatureColours). One GL_LINES buffer per target, rebuilt only when its
// triangles or placement change (TargetBufferBook); the curves themselves come from the
// FeatureCurveCache (once per blob), so neither a frame nor a mesh edit recomputes them.
// Lines are widened to a few pixels in a geometry shader (core profile has no wide lines).
// Needs a current context.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include <QColor>
#include <QOpenGLExtraFunctions>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/feature_geometry.hpp"
#include "hexforge/gui/target_geometry.hpp"

class QOpenGLShaderProgram;

namespace hexforge::kernel {
class DocumentState;
}

namespace hexforge::gui {

class FeatureRenderer : protected QOpenGLExtraFunctions {
 public:
  FeatureRenderer();
  ~FeatureRenderer();
  void initialize();
  void release();
  void sync(const kernel::DocumentState& state, FeatureCurveCache& cache);
  // `colour(target, curve)`: the curve's colour, or an invalid QColor to leave it out (a
  // hidden target's curves).
  using Colours = std::function<QColor(std::uint32_t target, std::size_t curve)>;
  void render(const Camera& camera, const Colours& colour);
  std::size_t builds() const { return builds_; }  // line buffers built so far (tests)

 private:
  struct Buffers {
    unsigned vao = 0, vbo = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
  };
  void drop(Buffers& b);

  std::unique_ptr<QOpenGLShaderProgram> program_;
  TargetBufferBook book_;
  std::map<std::uint32_t, Buffers> buffers_;  // by target id
  std::size_t builds_ = 0;
  bool initialized_ = false;
};

}  // namespace hexforge::gui
