#include "untangle/untangle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "hexforge/kernel/hex_tables.hpp"
#include "hexforge/kernel/quality.hpp"
#include "untangle/foldover_energy.hpp"
#include "untangle/lbfgs_memory.hpp"

namespace hexforge::operators::untangle {

using kernel::Vec3;

namespace {

constexpr std::uint32_t kFixed = std::numeric_limits<std::uint32_t>::max();
constexpr double kArmijo = 1e-4;
constexpr int kHalvings = 40;

std::array<Vec3, 8> cornersOf(const std::vector<Vec3>& pos, const std::array<std::uint32_t, 8>& hex) {
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k) c[k] = pos[hex[k]];
  return c;
}

// 1 / the reference edge length of each hex: the mean of its 12 edges in the input, so the
// reference cube has the hex's own size (a refined region's small hexes are not measured
// against the coarse ones'). A hex whose edges all collapsed takes the mean over all.
std::vector<double> inverseScales(const UntangleProblem& pb) {
  std::vector<double> mean(pb.hexes.size());
  double sum = 0;
  std::size_t counted = 0;
  for (std::size_t h = 0; h < pb.hexes.size(); ++h) {
    double total = 0;
    const auto& hex = pb.hexes[h];
    for (const auto& e : kernel::hex::kEdgeCorners) total += (pb.positions[hex[e[1]]] - pb.positions[hex[e[0]]]).norm();
    mean[h] = total / 12;
    if (mean[h] > 0 && std::isfinite(mean[h])) sum += mean[h], ++counted;
  }
  const double fallback = counted ? sum / double(counted) : 1.0;
  std::vector<double> inv(pb.hexes.size());
  for (std::size_t h = 0; h < pb.hexes.size(); ++h)
    inv[h] = 1 / (mean[h] > 0 && std::isfinite(mean[h]) ? mean[h] : fallback);
  return inv;
}

struct Evaluation {
  double energy = 0;
  double minDet = 0;
  std::size_t samplesAtOrBelowFloor = 0;
};

// The problem's state as the optimiser sees it: the free vertices' coordinates as one
// vector x (3 per vertex, in ascending local index), the energy and its gradient there.
class Objective {
 public:
  Objective(UntangleProblem& pb, const UntangleConstraints& constraints, const UntangleOptions& options)
      : pb_(pb), constraints_(constraints), options_(options), invScale_(inverseScales(pb)),
        varOf_(pb.positions.size(), kFixed), gradient_(pb.positions.size()) {
    for (std::uint32_t v = 0; v < pb.positions.size(); ++v)
      if (pb.free[v]) varOf_[v] = std::uint32_t(freeList_.size()), freeList_.push_back(v);
    double sum = 0;
    for (double s : invScale_) sum += 1 / s;
    meanScale_ = invScale_.empty() ? 1.0 : sum / double(invScale_.size());
  }

  std::size_t variables() const { return 3 * freeList_.size(); }
  double meanScale() const { return meanScale_; }

  Eigen::VectorXd current() const {
    Eigen::VectorXd x(variables());
    for (std::size_t i = 0; i < freeList_.size(); ++i) x.segment<3>(3 * i) = pb_.positions[freeList_[i]];
    return x;
  }

  // Puts the constrained vertices of x where the constraint hook says.
  void project(Eigen::VectorXd& x) const {
    if (!constraints_.project) return;
    for (std::uint32_t v : constraints_.projected) {
      const std::uint32_t i = v < varOf_.size() ? varOf_[v] : kFixed;
      if (i == kFixed) continue;  // not free: nothing to constrain
      const kernel::VertexId id = pb_.ids.empty() ? v : pb_.ids[v];
      x.segment<3>(3 * i) = constraints_.project(id, Vec3(x.segment<3>(3 * i)));
    }
  }

  // Sets the positions to x and evaluates there; `g` gets the gradient (free vertices).
  Evaluation evaluate(const Eigen::VectorXd& x, double eps, Eigen::VectorXd& g) {
    for (std::size_t i = 0; i < freeList_.size(); ++i) pb_.positions[freeList_[i]] = x.segment<3>(3 * i);
    std::fill(gradient_.begin(), gradient_.end(), Vec3::Zero());
    Evaluation out;
    out.minDet = std::numeric_limits<double>::infinity();
    std::array<Vec3, 8> gh;
    for (std::size_t h = 0; h < pb_.hexes.size(); ++h) {
      const auto& hex = pb_.hexes[h];
      const HexEnergy e =
          hexEnergy(cornersOf(pb_.positions, hex), invScale_[h], eps, options_.theta, options_.floor, &gh);
      out.energy += e.energy;
      out.minDet = std::min(out.minDet, e.minDet);
      out.samplesAtOrBelowFloor += std::size_t(e.samplesAtOrBelowFloor);
      for (int k = 0; k < 8; ++k) gradient_[hex[k]] += gh[k];
    }
    g.resize(variables());
    for (std::size_t i = 0; i < freeList_.size(); ++i) g.segment<3>(3 * i) = gradient_[freeList_[i]];
    return out;
  }

 private:
  UntangleProblem& pb_;
  const UntangleConstraints& constraints_;
  const UntangleOptions& options_;
  std::vector<double> invScale_;
  std::vector<std::uint32_t> varOf_;     // per local vertex: its variable block, or kFixed
  std::vector<std::uint32_t> freeList_;  // ascending
  std::vector<Vec3> gradient_;           // per local vertex, scratch
  double meanScale_ = 1;
};

}  // namespace

std::vector<std::uint32_t> invalidHexes(const UntangleProblem& problem, double floor, double* minScaledJacobian) {
  std::vector<std::uint32_t> out;
  double least = std::numeric_limits<double>::infinity();
  for (std::uint32_t h = 0; h < problem.hexes.size(); ++h) {
    const double sj = kernel::scaledJacobian(cornersOf(problem.positions, problem.hexes[h]));
    least = std::min(least, sj);
    if (!(sj > floor && sj > 0)) out.push_back(h);
  }
  if (minScaledJacobian) *minScaledJacobian = least;
  return out;
}

UntangleResult untangle(UntangleProblem& pb, const UntangleConstraints& constraints, const UntangleOptions& options) {
  UntangleResult result;
  const double floor = std::max(0.0, options.floor);
  result.invalid = invalidHexes(pb, floor, &result.minScaledJacobianBefore);
  result.minScaledJacobianAfter = result.minScaledJacobianBefore;
  if (result.invalid.empty()) {
    result.untangled = true;
    return result;
  }
  Objective objective(pb, constraints, options);
  if (objective.variables() == 0) return result;

  Eigen::VectorXd x = objective.current();
  objective.project(x);
  Eigen::VectorXd g, gTrial;
  // The paper's first ε: small next to the worst inversion (in reference units).
  Evaluation e = objective.evaluate(x, 1.0, g);
  double eps = std::sqrt(1e-12 + 0.04 * std::min(e.minDet, 0.0) * std::min(e.minDet, 0.0));
  e = objective.evaluate(x, eps, g);
  double previousEnergy = e.energy;
  LbfgsMemory memory(std::size_t(std::max(0, options.memory)));

  // Valid for the kernel: the samples say so (no square root), then the kernel's own test
  // on every hex confirms it (its sums may round differently near zero).
  auto valid = [&](const Evaluation& at) {
    if (at.samplesAtOrBelowFloor != 0) return false;
    return invalidHexes(pb, floor).empty();
  };
  if (valid(e)) {
    result.untangled = true;
  }
  int stallStages = 0;
  for (int stage = 0; !result.untangled && stage < options.maxStages && result.iterations < options.maxIterations;
       ++stage) {
    ++result.stages;
    memory.clear();
    e = objective.evaluate(x, eps, g);
    bool movedThisStage = false;
    for (int it = 0; it < options.stageIterations && result.iterations < options.maxIterations; ++it) {
      if (options.checkpoint) options.checkpoint(double(result.iterations) / options.maxIterations);
      Eigen::VectorXd d;
      double gd = 0;
      if (!memory.empty()) {
        d = memory.direction(g);
        gd = g.dot(d);
      }
      if (memory.empty() || !(gd < 0)) {
        // Steepest descent, scaled so that the largest move is a tenth of a reference edge.
        memory.clear();
        const double gmax = g.lpNorm<Eigen::Infinity>();
        if (!(gmax > 0)) break;
        d = -g * (0.1 * objective.meanScale() / gmax);
        gd = g.dot(d);
      }
      // Backtracking (Armijo) on the projected trial points.
      double alpha = 1;
      bool accepted = false;
      Eigen::VectorXd xTrial;
      Evaluation trial;
      for (int k = 0; k < kHalvings; ++k, alpha *= 0.5) {
        xTrial = x + alpha * d;
        objective.project(xTrial);
        trial = objective.evaluate(xTrial, eps, gTrial);
        if (std::isfinite(trial.energy) && trial.energy <= e.energy + kArmijo * alpha * gd) {
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        objective.evaluate(x, eps, g);  // back to x's positions
        break;
      }
      ++result.iterations;
      movedThisStage = true;
      memory.push(xTrial - x, gTrial - g);
      const double decrease = e.energy - trial.energy;
      x = std::move(xTrial);
      std::swap(g, gTrial);
      e = trial;
      if (valid(e)) {
        result.untangled = true;
        break;
      }
      // This ε's minimum is reached (to rounding): on to the next ε.
      if (!(decrease > 1e-12 * std::abs(e.energy))) break;
    }
    if (result.untangled) break;
    stallStages = movedThisStage ? 0 : stallStages + 1;
    if (stallStages >= 3) break;  // no step lowers the energy for any ε: stuck
    // The paper's update: ε follows the least determinant down, faster while the energy
    // drops fast (σ), and becomes negligible once every determinant is positive enough.
    const double sigma = std::max(1 - e.energy / previousEnergy, 0.1);
    const double mu = (1 - sigma) * chi(e.minDet, eps);
    eps = e.minDet < mu ? 2 * std::sqrt(mu * (mu - e.minDet)) : 1e-10;
    previousEnergy = e.energy;
  }
  result.invalid = invalidHexes(pb, floor, &result.minScaledJacobianAfter);
  result.untangled = result.invalid.empty();
  return result;
}

}  // namespace hexforge::operators::untangle
