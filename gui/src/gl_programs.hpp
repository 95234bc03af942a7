#pragma once
// What every renderer of the viewport does the same way: link a shader program from its
// stages (a link failure is an exception naming the log), and hand the camera's double
// matrices to Qt's float ones. One copy for the mesh, target and feature-curve renderers.

#include <memory>
#include <stdexcept>

#include <QMatrix4x4>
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

}  // namespace hexforge::gui
