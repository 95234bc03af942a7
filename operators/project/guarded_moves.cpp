#include "project/guarded_moves.hpp"

#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {

using namespace kernel;

bool GuardedMoves::acceptable(VertexId v, const Vec3& p) const {
  const Mesh& mesh = tx_.mesh();
  bool ok = true;
  mesh.forEachCorner(v, [&](HexId h, int corner) {
    if (!ok) return;
    std::array<Vec3, 8> corners = mesh.cornerPositions(h);
    // A hex already under the floor may not get worse; one above it may not fall below.
    const double before = scaledJacobian(corners);
    corners[corner] = p;
    const double bound = before > 0 ? std::min(floor_, before) : before;
    if (bound > 0 && before >= floor_) ok = scaledJacobianAtLeast(corners, bound);
    else {
      const double after = scaledJacobian(corners);
      ok = after >= bound && (before <= 0 || after > 0);
    }
  });
  return ok;
}

double GuardedMoves::move(VertexId v, const Vec3& to) {
  const Vec3 from = tx_.mesh().position(v);
  if (to == from) return 1;
  if (free_) {
    tx_.moveVertex(v, to);
    ++moved_;
    return 1;
  }
  double step = 1;
  for (int i = 0; i <= halvings_; ++i, step *= 0.5) {
    const Vec3 p = from + step * (to - from);
    if (acceptable(v, p)) {
      tx_.moveVertex(v, p);
      ++moved_;
      return step;
    }
  }
  ++held_;
  return 0;
}

}  // namespace hexforge::operators
