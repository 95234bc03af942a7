#include "hexforge/gui/offscreen_render.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include <QBuffer>
#include <QByteArray>
#include <QGuiApplication>
#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QSurfaceFormat>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/mesh_renderer.hpp"
#include "hexforge/gui/scene.hpp"
#include "hexforge/gui/target_renderer.hpp"
#include "hexforge/storage/atomic_write.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "hexforge/storage/project.hpp"
#include "display_support.hpp"

namespace hexforge::gui {

void parseSize(const std::string& text, int& width, int& height) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    width = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("");
    height = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw std::invalid_argument("--size must be WIDTHxHEIGHT, e.g. 800x600 (got '" + text + "')");
  }
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::invalid_argument("--size must be between 16x16 and 8192x8192 (got '" + text + "')");
}

namespace {

struct GlTarget {
  QOffscreenSurface surface;
  QOpenGLContext context;
  std::unique_ptr<QOpenGLFramebufferObject> fbo;
  MeshRenderer renderer;
  TargetRenderer targets;

  GlTarget(int w, int h) {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    context.setFormat(format);
    if (!context.create()) throw std::runtime_error("cannot create an OpenGL 3.3 core context");
    surface.setFormat(context.format());
    surface.create();
    if (!context.makeCurrent(&surface)) throw std::runtime_error("cannot make the OpenGL context current");
    QOpenGLFramebufferObjectFormat f;
    f.setAttachment(QOpenGLFramebufferObject::Depth);
    // 4× multisampling unless HEXFORGE_RENDER_SAMPLES says otherwise (0: none).
    const char* samples = std::getenv("HEXFORGE_RENDER_SAMPLES");
    f.setSamples(samples && *samples ? std::atoi(samples) : 4);
    fbo = std::make_unique<QOpenGLFramebufferObject>(w, h, f);
    renderer.initialize();
    targets.initialize();
  }
  ~GlTarget() {
    context.makeCurrent(&surface);
    renderer.release();
    targets.release();
    fbo.reset();
    context.doneCurrent();
  }
};

}  // namespace

QImage renderScene(Scene& scene, const Camera& camera, const RenderStyle& style, const kernel::DocumentState* state) {
  GlTarget gl(camera.width(), camera.height());
  gl.fbo->bind();
  gl.renderer.sync(scene.geometry());
  if (state) gl.targets.sync(*state);
  gl.renderer.render(camera, style, -1, {}, [&] { gl.targets.render(camera, {}); });
  gl.context.functions()->glFinish();
  QImage image = gl.fbo->toImage();
  gl.fbo->release();
  return image;
}

int renderFile(const RenderRequest& request) {
  if (request.output.extension() != ".png") throw std::invalid_argument("the output of render is a .png file: " + request.output.string());
  Camera camera;
  camera.setViewport(request.width, request.height);
  if (!camera.setStandardView(request.view))
    throw std::invalid_argument("unknown --view '" + request.view + "' (iso, front, back, left, right, top, bottom)");

  // Load first: a bad file costs no X server.
  std::optional<storage::LoadedMesh> loaded;
  storage::Project::Opened opened;
  const kernel::Mesh* mesh = nullptr;
  if (request.input.extension() == storage::kProjectExtension) {
    opened = storage::Project::openForReading(request.input);
    mesh = &opened.document->mesh();
  } else {
    loaded = storage::loadMesh(request.input);
    mesh = &loaded->mesh;
  }

  PrivateXServer xserver;
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) xserver.start();
  // xcb, whatever the caller's QT_QPA_PLATFORM says: only it gives GL contexts here.
  ::setenv("QT_QPA_PLATFORM", "xcb", 1);
  ensureRuntimeDir();
  int argc = 1;
  char name[] = "hexforge";
  char* argv[] = {name, nullptr};
  QGuiApplication app(argc, argv);

  Scene scene(*mesh);
  if (opened.document) scene.setTint([&](kernel::FaceRef f) { return groupTint(opened.document->state(), f); });
  Vec3 lo, hi;
  scene.bounds(lo, hi);
  if (opened.document) TargetBounds().grow(opened.document->state().targets(), lo, hi);
  camera.fit(lo, hi);
  RenderStyle style;
  style.colorBySj = request.colorBySj;
  if (request.benchmarkFrames > 0) {
    GlTarget gl(request.width, request.height);
    gl.fbo->bind();
    gl.renderer.sync(scene.geometry());
    const kernel::DocumentState* state = opened.document ? &opened.document->state() : nullptr;
    if (state) gl.targets.sync(*state);  // a frame draws the targets too, as the viewport's does
    std::vector<double> ms;
    for (int i = 0; i < request.benchmarkFrames + 1; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      camera.orbit(2, 0);  // a new view each frame, as while orbiting
      gl.renderer.render(camera, style, -1, {}, [&] { gl.targets.render(camera, {}); });
      gl.context.functions()->glFinish();
      const double t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (i > 0) ms.push_back(t);  // the first frame compiles shaders and uploads
    }
    std::sort(ms.begin(), ms.end());
    std::printf("{\"name\": \"gui.frame\", \"size\": %zu, \"unit\": \"ms\", \"median\": %.3f, \"min\": %.3f, \"max\": %.3f, "
                "\"runs\": %zu, \"faces\": %zu, \"pixels\": \"%dx%d\", \"renderer\": \"%s\"}\n",
                mesh->liveHexCount(), ms[ms.size() / 2], ms.front(), ms.back(), ms.size(), scene.surface().quadCount(),
                request.width, request.height,
                reinterpret_cast<const char*>(gl.context.functions()->glGetString(GL_RENDERER)));
    camera.setStandardView(request.view);
    camera.fit(lo, hi);
  }
  const QImage image = renderScene(scene, camera, style, opened.document ? &opened.document->state() : nullptr);
  // Encoded in memory, then written like every other file (never over a project or an
  // input, whatever the path names; all or nothing).
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (image.isNull() || !image.save(&buffer, "PNG")) throw std::runtime_error("cannot encode " + request.output.string());
  storage::writeFileAtomically(request.output, std::string_view(png.constData(), std::size_t(png.size())));
  return 0;
}

}  // namespace hexforge::gui
