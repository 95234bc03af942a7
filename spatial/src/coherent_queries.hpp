#pragma once
// Batched closest-point queries, in parallel blocks, each query bounded by the one before
// it in its block: the answer for q_i is no farther than |q_i − q_{i−1}| plus the distance
// found for q_{i−1} (the triangle inequality), so for queries in a spatially coherent
// order (Morton-sorted target points) Embree starts with a tight radius and prunes at once
// instead of shrinking an infinite one. The bound is widened by a margin for rounding and
// a query that finds nothing within it is asked again unbounded, so every answer is the
// one an unbounded query gives — the same bits whatever the blocks, threads or order.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::spatial::detail {

// query(p, bound) → Result; found(result) and distance(result) read it.
template <class Result, class Query, class Found, class Distance>
std::vector<Result> coherentClosestPoints(std::span<const kernel::Vec3> queries, double maxDistance, Query&& query,
                                          Found&& found, Distance&& distance) {
  std::vector<Result> out(queries.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, queries.size(), 256), [&](const tbb::blocked_range<std::size_t>& r) {
    bool previous = false;
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      double bound = maxDistance;
      if (previous) {
        const double chained = distance(out[i - 1]) + (queries[i] - queries[i - 1]).norm();
        const double scale = queries[i].cwiseAbs().maxCoeff();
        bound = std::min(maxDistance, chained * (1 + 1e-9) + 1e-12 * (1 + scale));
      }
      out[i] = query(queries[i], bound);
      if (!found(out[i]) && bound < maxDistance) out[i] = query(queries[i], maxDistance);
      previous = found(out[i]);
    }
  });
  return out;
}

}  // namespace hexforge::spatial::detail
