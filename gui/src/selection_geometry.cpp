#include "hexforge/gui/selection_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace hexforge::gui {

using namespace hexforge::kernel;

std::vector<VertexId> selectionVertices(const Mesh& mesh, const Selection& s) {
  std::vector<VertexId> out(s.vertices);
  for (const auto& [a, b] : s.edges) out.push_back(a), out.push_back(b);
  for (const FaceRef& f : s.faces)
    if (mesh.isLive(f.hex))
      for (VertexId v : mesh.faceVertices(f)) out.push_back(v);
  for (HexId h : s.hexes)
    if (mesh.isLive(h))
      for (VertexId v : mesh.vertices(h)) out.push_back(v);
  std::erase_if(out, [&](VertexId v) { return !mesh.isVertexLive(v); });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Vec3 centroidOf(const Mesh& mesh, const std::vector<VertexId>& vertices) {
  Vec3 c = Vec3::Zero();
  for (VertexId v : vertices) c += mesh.position(v);
  return vertices.empty() ? c : Vec3(c / double(vertices.size()));
}

namespace {
// The sign that makes the largest-magnitude component positive.
Vec3 canonical(const Vec3& v) {
  int k = 0;
  v.cwiseAbs().maxCoeff(&k);
  return v[k] < 0 ? Vec3(-v) : v;
}
}  // namespace

Eigen::Matrix3d localAxes(const Mesh& mesh, const std::vector<VertexId>& vertices) {
  const Vec3 c = centroidOf(mesh, vertices);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (VertexId v : vertices) {
    const Vec3 d = mesh.position(v) - c;
    cov += d * d.transpose();
  }
  const double scale = cov.trace();
  if (vertices.size() < 2 || !(scale > 0)) return Eigen::Matrix3d::Identity();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // eigenvalues ascending
  const Vec3 lambda = eig.eigenvalues();
  const double tie = 1e-9 * scale;
  Vec3 z = canonical(eig.eigenvectors().col(0));
  Vec3 x = eig.eigenvectors().col(2);
  if (lambda[1] < tie) {
    // Collinear: only X is determined; Z the world axis most perpendicular to it.
    x = canonical(x);
    int k = 0;
    x.cwiseAbs().minCoeff(&k);
    z = canonical((Vec3::Unit(k) - Vec3::Unit(k).dot(x) * x).normalized());
  } else if (lambda[2] - lambda[1] < tie) {
    // Two equal spreads (a square): X is the world axis that lies most in their plane.
    int k = 0;
    Vec3 inPlane;
    for (int i = 0; i < 3; ++i) inPlane[i] = 1 - std::abs(z[i]);
    inPlane.maxCoeff(&k);
    x = Vec3::Unit(k) - Vec3::Unit(k).dot(z) * z;
  }
  x = canonical(x.normalized());
  const Vec3 y = z.cross(x);
  Eigen::Matrix3d frame;
  frame << x, y, z;
  return frame;
}

}  // namespace hexforge::gui
