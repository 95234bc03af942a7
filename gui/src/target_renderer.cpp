#include "hexforge/gui/target_renderer.hpp"

#include <algorithm>
#include <stdexcept>

#include <QMatrix4x4>
#include <QOpenGLShaderProgram>

#include "hexforge/kernel/document_state.hpp"
#include "gl_programs.hpp"

namespace hexforge::gui {
namespace {

const char* kTargetVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view;
uniform mat4 projection;
out vec3 viewPosition;
void main() {
  vec4 p = view * vec4(position, 1.0);
  viewPosition = p.xyz;
  gl_Position = projection * p;
}
)";

// Flat shading from the screen-space derivatives of the position: no normals to store
// (a target's file may have none, or inconsistent winding), lit the same from both sides.
const char* kTargetFragment = R"(#version 330 core
in vec3 viewPosition;
uniform vec4 colour;
out vec4 fragColor;
void main() {
  vec3 n = normalize(cross(dFdx(viewPosition), dFdy(viewPosition)));
  float light = 0.35 + 0.65 * abs(dot(n, normalize(vec3(0.35, 0.45, 1.0))));
  fragColor = vec4(colour.rgb * light, colour.a);
}
)";

}  // namespace

TargetRenderer::TargetRenderer() = default;
TargetRenderer::~TargetRenderer() = default;

void TargetRenderer::initialize() {
  initializeOpenGLFunctions();
  program_ = linkProgram(kTargetVertex, kTargetFragment);
  initialized_ = true;
}

void TargetRenderer::drop(Buffers& b) {
  glDeleteBuffers(1, &b.vbo);
  glDeleteBuffers(1, &b.ibo);
  glDeleteVertexArrays(1, &b.vao);
  b = {};
}

void TargetRenderer::release() {
  if (!initialized_) return;
  for (auto& [id, b] : buffers_) drop(b);
  buffers_.clear();
  book_.clear();
  program_.reset();
  initialized_ = false;
}

void TargetRenderer::sync(const kernel::DocumentState& state) {
  if (!initialized_) return;
  const TargetBufferBook::Changes changes = book_.sync(state.targets());
  for (std::uint32_t id : changes.drop)
    if (auto it = buffers_.find(id); it != buffers_.end()) {
      drop(it->second);
      buffers_.erase(it);
    }
  for (const kernel::Target* t : changes.rebuild) {
    const TargetVertexData data = targetVertexData(*t);
    Buffers& b = buffers_[t->id];
    uploadPositions(*this, b.vao, b.vbo, data.positions);
    if (b.ibo == 0) glGenBuffers(1, &b.ibo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(std::uint32_t)), data.indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    b.indices = data.indices.size();
    ++builds_;
  }
}

void TargetRenderer::render(const Camera& camera, const Looks& looks) {
  if (!initialized_ || buffers_.empty()) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  // The colour blends; the framebuffer's alpha stays opaque (1): a widget or an image
  // read back with alpha below 1 would show the window or the PNG's background through.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  program_->bind();
  program_->setUniformValue("view", toQt(camera.view()));
  program_->setUniformValue("projection", toQt(camera.projection()));
  for (const auto& [id, b] : buffers_) {
    const TargetLook look = looks ? looks(id) : TargetLook{};
    if (!look.shown || look.opacity <= 0 || b.indices == 0) continue;
    program_->setUniformValue("colour", QVector4D(look.colour.redF(), look.colour.greenF(), look.colour.blueF(),
                                                  float(std::min(look.opacity, 1.0))));
    glBindVertexArray(b.vao);
    glDrawElements(GL_TRIANGLES, GLsizei(b.indices), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  program_->release();
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

}  // namespace hexforge::gui
