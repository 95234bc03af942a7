#pragma once
// The untangling solver: pure math over positions, hex connectivity and which vertices
// may move — no Mesh, no transaction (core.untangle, untangle.cpp, reads the mesh and
// writes the moves). Garanzha et al. 2021 ("Foldover-free maps in 50 lines of code"):
// the energy of foldover_energy.hpp summed over the hexes' samples, minimised by L-BFGS
// for a decreasing sequence of ε (the paper's schedule), stopping as soon as every hex's
// scaled Jacobian (kernel::scaledJacobian, the kernel's own test) is above the floor.
//
// Serial and free of libm calls other than sqrt: the same input gives the same bits on
// any machine and with any number of threads.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::operators::untangle {

struct UntangleProblem {
  // Every vertex the hexes name, by local index; the solver moves the free ones in place.
  std::vector<kernel::Vec3> positions;
  // The mesh's id of each local vertex (what UntangleConstraints::project is told);
  // empty: the local index is the id.
  std::vector<kernel::VertexId> ids;
  // Per local vertex: 1 = may move.
  std::vector<std::uint8_t> free;
  // The hexes that take part, as local vertex indices in VTK order. A hex with no free
  // vertex cannot change: leave it out (the operator refuses before solving if one of those
  // is inverted).
  std::vector<std::array<std::uint32_t, 8>> hexes;
};

// The hook for boundary constraints (target surfaces, tangent planes): free vertices that
// must stay on something. After every trial step of the line search (and so after every
// accepted step), each listed vertex is put where `project` says — the admissible point
// for the position the unconstrained step proposed (e.g. the closest point of a target
// surface). The line search judges the projected point, so every accepted step lowers the
// energy of what is really there. `project` must be deterministic (same bits for the same
// arguments) for the untangling to be. Empty: every free vertex moves freely.
struct UntangleConstraints {
  std::vector<std::uint32_t> projected;  // local indices of free vertices
  std::function<kernel::Vec3(kernel::VertexId vertex, const kernel::Vec3& proposed)> project;
};

struct UntangleOptions {
  double floor = 0;           // every hex must end with scaled Jacobian > floor (and > 0)
  int maxIterations = 2000;   // L-BFGS iterations over all ε stages
  int maxStages = 100;        // ε stages
  int stageIterations = 100;  // L-BFGS iterations per ε stage at most
  double theta = 0.5;         // weight of the volume term
  int memory = 8;             // L-BFGS pairs kept
  // Called once per iteration (cancellation: may throw; the operator's Progress::checkpoint).
  std::function<void(double fraction)> checkpoint;
};

struct UntangleResult {
  bool untangled = false;
  int iterations = 0, stages = 0;
  // Indices into problem.hexes whose scaled Jacobian is not above the floor, ascending
  // (all of them when untangled is false; none otherwise).
  std::vector<std::uint32_t> invalid;
  double minScaledJacobianBefore = 0, minScaledJacobianAfter = 0;
};

// Leaves problem.positions at the untangled positions when it succeeds and at the last
// iterate when it does not (the caller then discards them).
UntangleResult untangle(UntangleProblem& problem, const UntangleConstraints& constraints = {},
                        const UntangleOptions& options = {});

// The hexes of `problem` (indices) whose scaled Jacobian at `problem.positions` is not
// above `floor`, and the least scaled Jacobian.
std::vector<std::uint32_t> invalidHexes(const UntangleProblem& problem, double floor,
                                        double* minScaledJacobian = nullptr);

}  // namespace hexforge::operators::untangle
