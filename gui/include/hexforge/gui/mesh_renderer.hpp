#pragma once
// Draws a Scene with OpenGL 3.3 core: shaded quads (flat normals, optional colour by
// scaled Jacobian), their edges (in the fragment shader), the hovered face, selected faces, and overlays of
// points and segments (hovered edge / vertex, selected vertices and edges, hanging
// vertices). Used by the viewport widget and by the offscreen `hexforge render`; needs
// a current QOpenGLContext for every call.

#include <functional>
#include <memory>
#include <vector>

#include <QColor>
#include <QOpenGLExtraFunctions>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/surface_geometry.hpp"

class QOpenGLShaderProgram;

namespace hexforge::gui {

struct RenderStyle {
  bool colorBySj = false;
  bool groups = true;  // faces in a side set, or of a hex in a block, in the group's colour
  bool edges = true;
  QColor background{235, 237, 240};
  QColor surface{178, 190, 205};
  QColor edge{40, 44, 52};
};

// Points and segments drawn over the surface, each group in one colour.
struct Overlay {
  std::vector<float> points;    // xyz per point
  std::vector<float> segments;  // xyz xyz per segment
  QColor color;
  float pointSize = 7;
  bool throughSurface = false;  // drawn over everything (the hovered element), else depth-tested
};

class MeshRenderer : protected QOpenGLExtraFunctions {
 public:
  MeshRenderer();
  ~MeshRenderer();
  void initialize();  // once, with the context current
  void release();     // before the context goes away
  // Uploads what changed in `geometry` since the last sync (only those slot runs).
  void sync(SurfaceGeometry& geometry);
  // `transparentPass` (the targets) runs after the opaque surface, before the overlays:
  // it is depth-tested against the mesh, and the markers stay crisp on top of it.
  void render(const Camera& camera, const RenderStyle& style, int hoverSlot, const std::vector<Overlay>& overlays,
              const std::function<void()>& transparentPass = {});

 private:
  void ensureIndices(std::size_t count);

  std::unique_ptr<QOpenGLShaderProgram> surfaceProgram_, flatProgram_;
  unsigned vao_ = 0, vbo_ = 0, triangles_ = 0;
  unsigned overlayVao_ = 0, overlayVbo_ = 0;
  std::size_t slots_ = 0;         // slots in the vertex buffer
  std::size_t indexedSlots_ = 0;  // slots the index buffer covers
  bool initialized_ = false;
};

}  // namespace hexforge::gui
