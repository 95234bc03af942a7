#include "untangle/lbfgs_memory.hpp"

#include <vector>

namespace hexforge::operators::untangle {

bool LbfgsMemory::push(Eigen::VectorXd s, Eigen::VectorXd y) {
  const double sy = s.dot(y);
  if (!(sy > 1e-12 * s.norm() * y.norm())) return false;
  if (capacity_ == 0) return false;
  if (pairs_.size() == capacity_) pairs_.pop_front();
  pairs_.push_back({std::move(s), std::move(y), 1 / sy});
  return true;
}

Eigen::VectorXd LbfgsMemory::direction(const Eigen::VectorXd& g) const {
  Eigen::VectorXd q = g;
  std::vector<double> alpha(pairs_.size());
  for (std::size_t i = pairs_.size(); i-- > 0;) {
    const Pair& p = pairs_[i];
    alpha[i] = p.rho * p.s.dot(q);
    q -= alpha[i] * p.y;
  }
  const Pair& newest = pairs_.back();
  q *= newest.s.dot(newest.y) / newest.y.squaredNorm();
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const Pair& p = pairs_[i];
    const double beta = p.rho * p.y.dot(q);
    q += (alpha[i] - beta) * p.s;
  }
  return -q;
}

}  // namespace hexforge::operators::untangle
