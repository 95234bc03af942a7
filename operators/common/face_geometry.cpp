#include "common/face_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace hexforge::operators {

using kernel::Vec3;

Vec3 faceNormal(const kernel::Mesh& mesh, kernel::FaceRef face) {
  const auto q = mesh.faceVertices(face);
  Vec3 n = Vec3::Zero();
  for (int k = 0; k < 4; ++k) n += mesh.position(q[k]).cross(mesh.position(q[(k + 1) % 4]));
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

Vec3 faceCentroid(const kernel::Mesh& mesh, kernel::FaceRef face) {
  Vec3 c = Vec3::Zero();
  for (kernel::VertexId v : mesh.faceVertices(face)) c += mesh.position(v);
  return c / 4.0;
}

double averageEdgeLength(const kernel::Mesh& mesh, kernel::FaceRef face) {
  const auto q = mesh.faceVertices(face);
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += (mesh.position(q[k]) - mesh.position(q[(k + 1) % 4])).norm();
  return sum / 4.0;
}

bool liesInsideQuad(const std::array<Vec3, 4>& q, const Vec3& p, double tolerance) {
  Vec3 lo = q[0], hi = q[0];
  for (const Vec3& c : q) lo = lo.cwiseMin(c), hi = hi.cwiseMax(c);
  if ((p.array() < lo.array() - tolerance).any() || (p.array() > hi.array() + tolerance).any()) return false;
  // Newton on the bilinear map (u, v) -> point, least squares in 3D.
  auto at = [&](double u, double v) {
    return Vec3((1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3]);
  };
  double u = 0.5, v = 0.5;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vec3 r = at(u, v) - p;
    const Vec3 du = (1 - v) * (q[1] - q[0]) + v * (q[2] - q[3]);
    const Vec3 dv = (1 - u) * (q[3] - q[0]) + u * (q[2] - q[1]);
    const double a = du.dot(du), b = du.dot(dv), c = dv.dot(dv), det = a * c - b * b;
    if (!(std::abs(det) > 0)) return false;
    const double su = -(c * du.dot(r) - b * dv.dot(r)) / det, sv = -(a * dv.dot(r) - b * du.dot(r)) / det;
    u = std::clamp(u + su, -0.5, 1.5), v = std::clamp(v + sv, -0.5, 1.5);
    if (std::abs(su) + std::abs(sv) < 1e-14) break;
  }
  constexpr double kMargin = 1e-6;  // in parameter space: points on the edges do not count
  if (u < kMargin || u > 1 - kMargin || v < kMargin || v > 1 - kMargin) return false;
  return (at(u, v) - p).norm() <= tolerance;
}

}  // namespace hexforge::operators
