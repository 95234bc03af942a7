// acme.twist: rotates vertices about an axis by an angle that grows linearly with their
// height along that axis — zero at the lowest selected vertex, `angle` at the highest.
// An example of a third-party plugin: it uses the SDK headers only, and leaves the
// checks the kernel makes anyway (live vertices, parameter ranges, inverted elements)
// to the kernel.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/plugin.hpp"

namespace acme {

using namespace hexforge::kernel;

namespace {

// Shortest text that reads back as the same double: "30", "12.5".
std::string formatNumber(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

class Twist final : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{
        .id = "acme.twist",
        .label = "Twist",
        .description = "Rotates vertices about an axis through their centre, by an angle proportional to their "
                       "height along that axis: the lowest selected vertex stays, the highest turns by `angle` "
                       "(counter-clockwise seen from the positive end of the axis). No selection twists every "
                       "vertex. Refused when the twist would invert an element.",
        .parameters = {{.name = "angle",
                        .type = ParamType::Real,
                        .defaultValue = 30.0,
                        .min = -180.0,
                        .max = 180.0,
                        .help = "rotation of the highest vertex, in degrees"},
                       {.name = "axis",
                        .type = ParamType::String,
                        .defaultValue = std::string("z"),
                        .choices = {"x", "y", "z"},
                        .help = "axis to twist about; height is measured along it"}},
        .accepts = kSelectVertices,
        .selectionRequired = false,
    };
    return d;
  }

  OperatorResult run(const OperatorInput& in, Transaction& tx) const override {
    const Mesh& mesh = tx.mesh();
    const double degrees = std::get<double>(in.parameters.at("angle"));
    const std::string& axisName = std::get<std::string>(in.parameters.at("axis"));
    // Height coordinate `a`; (b, c) span the plane of rotation, right-handed about `a`.
    const int a = axisName[0] - 'x', b = (a + 1) % 3, c = (a + 2) % 3;

    std::vector<VertexId> vertices = in.selection.vertices;
    if (vertices.empty()) {
      for (VertexId v = 0; v < mesh.vertexCount(); ++v)
        if (mesh.isVertexLive(v)) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    const std::string label =
        "Twist " + std::to_string(vertices.size()) + " vertices by " + formatNumber(degrees) + "°";

    double low = std::numeric_limits<double>::infinity(), high = -low, cb = 0, cc = 0;
    for (VertexId v : vertices) {
      const Vec3& p = mesh.position(v);
      low = std::min(low, p[a]);
      high = std::max(high, p[a]);
      cb += p[b];
      cc += p[c];
    }
    if (!(high > low))
      throw KernelError("acme.twist: the vertices have no extent along " + axisName +
                        ", so there is no height to twist by; select vertices at different heights or another axis");
    cb /= double(vertices.size());
    cc /= double(vertices.size());
    if (degrees == 0) return {label};  // nothing moves: no event

    const double radians = degrees * std::numbers::pi / 180.0;
    for (VertexId v : vertices) {
      // Read by value: moveVertex changes the position the reference would see.
      const Vec3 p = mesh.position(v);
      const double theta = radians * (p[a] - low) / (high - low);
      const double u = p[b] - cb, w = p[c] - cc;
      Vec3 q = p;
      q[b] = cb + std::cos(theta) * u - std::sin(theta) * w;
      q[c] = cc + std::sin(theta) * u + std::cos(theta) * w;
      if (q != p) tx.moveVertex(v, q);
    }
    return {label};
  }
};

void registerOperators(Registry& registry) { registry.addOperator(std::make_unique<Twist>()); }

}  // namespace

}  // namespace acme

HEXFORGE_PLUGIN("acme", ACME_TWIST_VERSION, acme::registerOperators)
