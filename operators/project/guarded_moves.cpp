#include "project/guarded_moves.hpp"

#include "hexforge/kernel/quality.hpp"

namespace hexforge::operators {

using namespace kernel;

double GuardedMoves::move(VertexId v, const Vec3& to) {
  const Mesh& mesh = tx_.mesh();
  const Vec3 from = mesh.position(v);
  // A move of the order of rounding (a vertex that has arrived, asked again) is no move.
  if ((to - from).squaredNorm() <= 1e-30 * (1 + from.squaredNorm())) return 1;
  if (free_) {
    tx_.moveVertex(v, to);
    ++moved_;
    return 1;
  }
  // The hexes around v, v's corner in each and what each had, measured once for all the
  // halvings: a hex at or above the floor keeps it when the samples the move changes do
  // (samplesAtCornerAtLeast); one already under it may not get worse, nor invert.
  around_.clear();
  mesh.forEachCorner(v, [&](HexId h, int corner) {
    const auto corners = mesh.cornerPositions(h);
    around_.push_back({.hex = h, .corner = corner, .before = scaledJacobian(corners), .corners = corners});
  });
  double step = 1;
  for (int i = 0; i <= halvings_; ++i, step *= 0.5) {
    const Vec3 p = from + step * (to - from);
    bool ok = true;
    for (Around& a : around_) {
      a.corners[a.corner] = p;
      if (a.before >= floor_ && a.before > 0) {
        ok = samplesAtCornerAtLeast(a.corners, a.corner, floor_);
      } else {
        const double after = scaledJacobian(a.corners);
        ok = after >= a.before && (a.before <= 0 || after > 0);
      }
      if (!ok) break;
    }
    if (ok) {
      tx_.moveVertex(v, p);
      ++moved_;
      return step;
    }
  }
  ++held_;
  return 0;
}

}  // namespace hexforge::operators
