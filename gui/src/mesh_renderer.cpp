#include "hexforge/gui/mesh_renderer.hpp"

#include <stdexcept>

#include <QOpenGLShaderProgram>

#include "gl_programs.hpp"

namespace hexforge::gui {
namespace {

const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float sj;
layout(location = 3) in float flags;
uniform mat4 mvp;
uniform mat3 normalMatrix;
uniform int hoverSlot;
out vec3 viewNormal;
out float quality;
out vec2 quadUv;
flat out int state;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  viewNormal = normalMatrix * normal;
  quality = sj;
  // Indexed draws: gl_VertexID is the index, 4 per slot, corners in order around the
  // quad: (0,0) (1,0) (1,1) (0,1). The quad's edges are where u or v is 0 or 1, found in
  // the fragment shader (no line geometry: drawing 4 lines per quad cost more than the
  // faces under a software renderer).
  int corner = gl_VertexID & 3;
  quadUv = vec2(corner == 1 || corner == 2 ? 1.0 : 0.0, corner >= 2 ? 1.0 : 0.0);
  state = int(flags + 0.5) | ((gl_VertexID / 4) == hoverSlot ? 2 : 0);
}
)";

const char* kSurfaceFragment = R"(#version 330 core
in vec3 viewNormal;
in float quality;
in vec2 quadUv;
flat in int state;
uniform int colorBySj;
uniform int showGroups;
uniform vec3 baseColor;
uniform int drawEdges;
uniform vec3 edgeColor;
out vec4 fragColor;
vec3 sjColor(float s) {
  s = clamp(s, 0.0, 1.0);
  vec3 bad = vec3(0.85, 0.12, 0.10), mid = vec3(0.96, 0.82, 0.22), good = vec3(0.22, 0.68, 0.32);
  return s < 0.5 ? mix(bad, mid, s * 2.0) : mix(mid, good, (s - 0.5) * 2.0);
}
// The Groups dock's swatch colour (QColor::fromHsv(id * 137.508 + 30, 150, 230)).
vec3 groupColor(int id) {
  float h = mod(float(id) * 137.508 + 30.0, 360.0) / 60.0;
  vec3 k = clamp(abs(mod(h + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  return (230.0 / 255.0) * mix(vec3(1.0), k, 150.0 / 255.0);
}
void main() {
  int group = state >> 2;
  vec3 c = colorBySj != 0 ? sjColor(quality) : (showGroups != 0 && group > 0 ? groupColor(group) : baseColor);
  if ((state & 1) != 0) c = vec3(1.0, 0.55, 0.10);
  if ((state & 2) != 0) c = mix(c, vec3(0.25, 0.55, 1.0), 0.45);
  vec3 n = normalize(viewNormal);
  // A light slightly above and right of the eye, two-sided: faces seen edge-on and
  // faces facing the viewer stay distinguishable.
  float light = 0.28 + 0.72 * abs(dot(n, normalize(vec3(0.35, 0.45, 1.0))));
  c *= light;
  if (drawEdges != 0) {
    // Distance to the nearest quad edge in pixels (screen-space derivatives of u, v).
    // Each of the two quads along an edge draws its half: about one pixel together.
    vec2 perPixel = max(fwidth(quadUv), vec2(1e-6));
    vec2 toEdge = min(quadUv, 1.0 - quadUv) / perPixel;
    float d = min(toEdge.x, toEdge.y);
    // Quads only a few pixels wide would be all edge: the lines fade out from 6 px
    // down to 2 px (zoom in to see them).
    float strength = clamp((1.0 / max(perPixel.x, perPixel.y) - 2.0) / 4.0, 0.0, 1.0);
    c = mix(c, edgeColor, strength * (1.0 - smoothstep(0.0, 1.0, d)));
  }
  fragColor = vec4(c, 1.0);
}
)";

const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 mvp;
uniform float pointSize;
uniform float depthBias;
void main() {
  gl_Position = mvp * vec4(position, 1.0);
  // Markers on the surface pulled slightly towards the eye: a point sprite is flat at
  // its vertex's depth and would otherwise sink into the faces meeting there.
  gl_Position.z -= depthBias * gl_Position.w;
  gl_PointSize = pointSize;
}
)";

const char* kFlatFragment = R"(#version 330 core
uniform vec4 color;
out vec4 fragColor;
void main() { fragColor = color; }
)";

}  // namespace

MeshRenderer::MeshRenderer() = default;
MeshRenderer::~MeshRenderer() = default;

void MeshRenderer::initialize() {
  initializeOpenGLFunctions();
  surfaceProgram_ = linkProgram(kSurfaceVertex, kSurfaceFragment);
  flatProgram_ = linkProgram(kFlatVertex, kFlatFragment);
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glGenBuffers(1, &triangles_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(7 * sizeof(float)));
  glBindVertexArray(0);

  glGenVertexArrays(1, &overlayVao_);
  glGenBuffers(1, &overlayVbo_);
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  initialized_ = true;
}

void MeshRenderer::release() {
  if (!initialized_) return;
  glDeleteBuffers(1, &vbo_);
  glDeleteBuffers(1, &triangles_);
  glDeleteBuffers(1, &overlayVbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteVertexArrays(1, &overlayVao_);
  surfaceProgram_.reset();
  flatProgram_.reset();
  initialized_ = false;
}

// The index buffer depends only on the slot count: two triangles per slot.
void MeshRenderer::ensureIndices(std::size_t count) {
  if (count <= indexedSlots_) return;
  std::vector<std::uint32_t> tri(count * 6);
  for (std::uint32_t s = 0; s < count; ++s) {
    const std::uint32_t b = s * 4;
    const std::uint32_t t[6] = {b, b + 1, b + 2, b, b + 2, b + 3};
    std::copy(t, t + 6, tri.begin() + s * 6);
  }
  glBindVertexArray(vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangles_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(tri.size() * 4), tri.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
  indexedSlots_ = count;
}

void MeshRenderer::sync(SurfaceGeometry& geometry) {
  bool resized = false;
  const auto runs = geometry.takeDirtyRuns(&resized);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  const auto& data = geometry.data();
  if (resized || geometry.slotCount() != slots_) {
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
    slots_ = geometry.slotCount();
  } else {
    for (const auto& [first, last] : runs)
      glBufferSubData(GL_ARRAY_BUFFER, GLintptr(std::size_t(first) * kFloatsPerSlot * sizeof(float)),
                      GLsizeiptr(std::size_t(last - first) * kFloatsPerSlot * sizeof(float)),
                      data.data() + std::size_t(first) * kFloatsPerSlot);
  }
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  ensureIndices(slots_);
}

void MeshRenderer::render(const Camera& camera, const RenderStyle& style, int hoverSlot,
                          const std::vector<Overlay>& overlays, const std::function<void()>& transparentPass) {
  glViewport(0, 0, camera.width(), camera.height());
  glClearColor(style.background.redF(), style.background.greenF(), style.background.blueF(), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  if (slots_ == 0) {
    if (transparentPass) transparentPass();
    return;
  }
  const QMatrix4x4 view = toQt(camera.view());
  const QMatrix4x4 mvp = toQt(camera.projection()) * view;

  // Faces pushed back a little so that the overlays' segments on them win the depth test.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  // Shown quads face outwards (counter-clockwise seen from outside, also the cut faces of
  // a clip), so the back halves of a closed surface need no shading at all.
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  surfaceProgram_->bind();
  surfaceProgram_->setUniformValue("mvp", mvp);
  surfaceProgram_->setUniformValue("normalMatrix", view.normalMatrix());
  surfaceProgram_->setUniformValue("hoverSlot", hoverSlot);
  surfaceProgram_->setUniformValue("colorBySj", style.colorBySj ? 1 : 0);
  surfaceProgram_->setUniformValue("showGroups", style.groups ? 1 : 0);
  surfaceProgram_->setUniformValue("baseColor", QVector3D(style.surface.redF(), style.surface.greenF(), style.surface.blueF()));
  surfaceProgram_->setUniformValue("drawEdges", style.edges ? 1 : 0);
  surfaceProgram_->setUniformValue("edgeColor", QVector3D(style.edge.redF(), style.edge.greenF(), style.edge.blueF()));
  glBindVertexArray(vao_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, triangles_);
  glDrawElements(GL_TRIANGLES, GLsizei(slots_ * 6), GL_UNSIGNED_INT, nullptr);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_CULL_FACE);
  glBindVertexArray(0);
  if (transparentPass) {
    transparentPass();
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
  }

  flatProgram_->bind();
  flatProgram_->setUniformValue("mvp", mvp);
  flatProgram_->setUniformValue("depthBias", 0.0f);

  // Overlays on the surface pass the depth test against the faces (pushed back by the
  // polygon offset); the hovered element is drawn over everything so it always shows.
  glEnable(GL_PROGRAM_POINT_SIZE);
  glBindVertexArray(overlayVao_);
  glBindBuffer(GL_ARRAY_BUFFER, overlayVbo_);
  for (const Overlay& o : overlays) {
    if (o.throughSurface) glDisable(GL_DEPTH_TEST);
    else glEnable(GL_DEPTH_TEST);
    flatProgram_->setUniformValue("color", o.color);
    flatProgram_->setUniformValue("pointSize", o.pointSize);
    if (!o.segments.empty()) {
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(o.segments.size() * sizeof(float)), o.segments.data(), GL_STREAM_DRAW);
      glDrawArrays(GL_LINES, 0, GLsizei(o.segments.size() / 3));
    }
    if (!o.points.empty()) {
      flatProgram_->setUniformValue("depthBias", 0.002f);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(o.points.size() * sizeof(float)), o.points.data(), GL_STREAM_DRAW);
      glDrawArrays(GL_POINTS, 0, GLsizei(o.points.size() / 3));
      flatProgram_->setUniformValue("depthBias", 0.0f);
    }
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glEnable(GL_DEPTH_TEST);
}

}  // namespace hexforge::gui
