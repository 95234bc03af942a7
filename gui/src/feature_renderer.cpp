#include "hexforge/gui/feature_renderer.hpp"

#include <stdexcept>

#include <QMatrix4x4>
#include <QOpenGLShaderProgram>
#include <QVector2D>

#include "hexforge/kernel/document_state.hpp"
#include "gl_programs.hpp"

namespace hexforge::gui {
namespace {

const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position, 1.0); }
)";

// Each segment becomes a screen-aligned quad `width` pixels wide. Depth: the quad keeps its
// segment's depth, pulled towards the eye by `depthBias` (of w, as the flat overlays do):
// a curve lying on the mesh's surface — which is where a paired chain ends up after
// projection — still wins against the faces there, while a curve behind the mesh stays
// hidden by it, so the picture keeps telling front from back. Targets write no depth, so
// the lines show over the veil of a target in front of them without any trick.
const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform float width;
uniform float depthBias;
void main() {
  vec4 a = gl_in[0].gl_Position, b = gl_in[1].gl_Position;
  if (a.w <= 0.0 || b.w <= 0.0) return;  // behind the eye (perspective): not drawn
  vec2 sa = a.xy / a.w * viewport, sb = b.xy / b.w * viewport;
  vec2 d = sb - sa;
  if (dot(d, d) < 1e-12) d = vec2(1.0, 0.0);
  vec2 n = normalize(vec2(-d.y, d.x)) * width / viewport;
  a.z -= depthBias * a.w;
  b.z -= depthBias * b.w;
  gl_Position = vec4(a.xy + n * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - n * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + n * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - n * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
)";

const char* kLineFragment = R"(#version 330 core
uniform vec4 color;
out vec4 fragColor;
void main() { fragColor = color; }
)";

}  // namespace

FeatureRenderer::FeatureRenderer() = default;
FeatureRenderer::~FeatureRenderer() = default;

void FeatureRenderer::initialize() {
  initializeOpenGLFunctions();
  program_ = linkProgram(kLineVertex, kLineFragment, kLineGeometry);
  initialized_ = true;
}

void FeatureRenderer::drop(Buffers& b) {
  glDeleteBuffers(1, &b.vbo);
  glDeleteVertexArrays(1, &b.vao);
  b = {};
}

void FeatureRenderer::release() {
  if (!initialized_) return;
  for (auto& [id, b] : buffers_) drop(b);
  buffers_.clear();
  book_.clear();
  program_.reset();
  initialized_ = false;
}

void FeatureRenderer::sync(const kernel::DocumentState& state, FeatureCurveCache& cache) {
  if (!initialized_) return;
  const TargetBufferBook::Changes changes = book_.sync(state.targets());
  for (std::uint32_t id : changes.drop)
    if (auto it = buffers_.find(id); it != buffers_.end()) {
      drop(it->second);
      buffers_.erase(it);
    }
  for (const kernel::Target* t : changes.rebuild) {
    const FeatureLineData data = featureLineData(*t, *cache.features(*t));
    Buffers& b = buffers_[t->id];
    uploadPositions(*this, b.vao, b.vbo, data.positions);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    b.ranges = data.ranges;
    ++builds_;
  }
  if (!changes.drop.empty()) cache.retain(state.targets());
}

void FeatureRenderer::render(const Camera& camera, const Colours& colour) {
  if (!initialized_ || buffers_.empty()) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);  // lines never hide one another or the overlays drawn after them
  glDisable(GL_CULL_FACE);
  program_->bind();
  program_->setUniformValue("mvp", toQt(camera.projection()) * toQt(camera.view()));
  program_->setUniformValue("viewport", QVector2D(float(camera.width()), float(camera.height())));
  program_->setUniformValue("width", 3.0f);
  program_->setUniformValue("depthBias", 0.003f);
  for (const auto& [id, b] : buffers_) {
    glBindVertexArray(b.vao);
    for (std::size_t c = 0; c < b.ranges.size(); ++c) {
      const QColor col = colour ? colour(id, c) : QColor(Qt::black);
      if (!col.isValid() || b.ranges[c].second == 0) continue;
      program_->setUniformValue("color", col);
      glDrawArrays(GL_LINES, GLint(b.ranges[c].first), GLsizei(b.ranges[c].second));
    }
  }
  glBindVertexArray(0);
  program_->release();
  glDepthMask(GL_TRUE);
}

}  // namespace hexforge::gui
