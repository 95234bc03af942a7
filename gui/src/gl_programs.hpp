#pragma once
// What every renderer of the viewport does the same way: link a shader program from its
// stages (a link failure is an exception naming the log), hand the camera's double
// matrices to Qt's float ones, and fill a vertex array's positions. One copy for the
// mesh, target and feature-curve renderers.

#include <memory>
#include <stdexcept>
#include <vector>

#include <QMatrix4x4>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

#include "hexforge/gui/camera.hpp"

namespace hexforge::gui {

// `geometry` may be nullptr (no geometry stage).
inline std::unique_ptr<QOpenGLShaderProgram> linkProgram(const char* vertex, const char* fragment,
                                                        const char* geometry = nullptr) {
  auto p = std::make_unique<QOpenGLShaderProgram>();
  if (!p->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
      (geometry && !p->addShaderFromSourceCode(QOpenGLShader::Geometry, geometry)) ||
      !p->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) || !p->link())
    throw std::runtime_error("OpenGL shader: " + p->log().toStdString());
  return p;
}

inline QMatrix4x4 toQt(const Mat4& m) {
  QMatrix4x4 q;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) q(r, c) = float(m(r, c));
  return q;
}

// Makes `vao` and `vbo` on first use and fills attribute 0 with `xyz` (3 floats a
// vertex). Leaves the vertex array bound, so a caller may attach an index buffer to it.
inline void uploadPositions(QOpenGLExtraFunctions& gl, unsigned& vao, unsigned& vbo, const std::vector<float>& xyz) {
  if (vao == 0) {
    gl.glGenVertexArrays(1, &vao);
    gl.glGenBuffers(1, &vbo);
  }
  gl.glBindVertexArray(vao);
  gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(xyz.size() * sizeof(float)), xyz.data(), GL_STATIC_DRAW);
  gl.glEnableVertexAttribArray(0);
  gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
}

}  // namespace hexforge::gui
