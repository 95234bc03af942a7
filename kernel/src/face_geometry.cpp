#include "hexforge/kernel/face_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::kernel {

Vec3 faceNormal(const Mesh& mesh, FaceRef face) {
  const auto q = mesh.faceVertices(face);
  Vec3 n = Vec3::Zero();
  for (int k = 0; k < 4; ++k) n += mesh.position(q[k]).cross(mesh.position(q[(k + 1) % 4]));
  const double length = n.norm();
  return length > 0 ? Vec3(n / length) : Vec3::Zero();
}

Vec3 faceCentroid(const Mesh& mesh, FaceRef face) {
  Vec3 c = Vec3::Zero();
  for (VertexId v : mesh.faceVertices(face)) c += mesh.position(v);
  return c / 4.0;
}

double averageEdgeLength(const Mesh& mesh, FaceRef face) {
  const auto q = mesh.faceVertices(face);
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += (mesh.position(q[k]) - mesh.position(q[(k + 1) % 4])).norm();
  return sum / 4.0;
}

Vec3 bilinearPoint(const std::array<Vec3, 4>& q, double u, double v) {
  return (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
}

std::optional<std::array<double, 2>> closestBilinearParameters(const std::array<Vec3, 4>& q, const Vec3& p) {
  double u = 0.5, v = 0.5;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vec3 r = bilinearPoint(q, u, v) - p;
    const Vec3 du = (1 - v) * (q[1] - q[0]) + v * (q[2] - q[3]);
    const Vec3 dv = (1 - u) * (q[3] - q[0]) + u * (q[2] - q[1]);
    const double a = du.dot(du), b = du.dot(dv), c = dv.dot(dv), det = a * c - b * b;
    if (!(std::abs(det) > 0)) return std::nullopt;
    const double su = -(c * du.dot(r) - b * dv.dot(r)) / det, sv = -(a * dv.dot(r) - b * du.dot(r)) / det;
    u = std::clamp(u + su, -0.5, 1.5);
    v = std::clamp(v + sv, -0.5, 1.5);
    if (std::abs(su) + std::abs(sv) < 1e-14) break;
  }
  return std::array<double, 2>{u, v};
}

}  // namespace hexforge::kernel
