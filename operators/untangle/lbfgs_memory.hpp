#pragma once
// The memory of limited-memory BFGS (Nocedal & Wright, "Numerical Optimization", 2nd ed.,
// algorithm 7.4, the two-loop recursion): the last few steps s and gradient changes y,
// which turn a gradient into a quasi-Newton direction. Plain loops in a fixed order, so
// the direction has the same bits on every machine.

#include <cstddef>
#include <deque>

#include <Eigen/Core>

namespace hexforge::operators::untangle {

class LbfgsMemory {
 public:
  explicit LbfgsMemory(std::size_t capacity) : capacity_(capacity) {}

  bool empty() const { return pairs_.empty(); }
  void clear() { pairs_.clear(); }

  // Keeps (s, y) when it has positive curvature (s·y > 0, which keeps the implied Hessian
  // positive definite even where the energy is not convex); false when it was skipped.
  bool push(Eigen::VectorXd s, Eigen::VectorXd y);

  // -H g, H the inverse Hessian approximation scaled by s·y / y·y of the newest pair.
  // Requires !empty().
  Eigen::VectorXd direction(const Eigen::VectorXd& g) const;

 private:
  struct Pair {
    Eigen::VectorXd s, y;
    double rho;  // 1 / (y·s)
  };
  std::size_t capacity_;
  std::deque<Pair> pairs_;  // oldest first
};

}  // namespace hexforge::operators::untangle
