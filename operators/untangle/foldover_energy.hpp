#pragma once
// The per-sample energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray & Sokolov,
// "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021), in 3D.
//
// A hex is sampled where the kernel's scaled Jacobian samples it (kernel/quality.hpp):
// its 8 corner frames (the edges kCornerFrame names, from the corner) and its centre frame
// (the principal axes, a quarter of the sums of the four parallel edges, so that a unit
// cube gives the identity there too). Each sample's Jacobian is J = G / s, G the frame and
// s the hex's reference edge length (the reference element is the cube of edge s), and
//
//   f(J) = (1 - θ) (tr(JᵀJ) / 3)^(3/2) / χ(det J, ε)  +  θ (det² J + 1) / χ(det J, ε),
//   χ(D, ε) = (D + sqrt(ε² + D²)) / 2.
//
// The first term is the 3D conformal distortion (scale-free: the paper's tr(JᵀJ)/χ^(2/3)
// raised to the power 3/2, which needs only square roots, so the bits do not depend on a
// libm's pow); the second keeps the volume near the reference. For ε > 0 both are finite
// and smooth for every J, inverted ones included; as ε → 0, χ(D, ε) → max(D, 0) and the
// energy becomes a barrier against non-positive determinants.

#include <array>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::operators::untangle {

inline constexpr int kSamples = 9;  // 8 corners, then the centre

// χ(D, ε), computed without cancellation for negative D (there it is ε² / (2 (sqrt(ε² + D²) - D))).
double chi(double d, double eps);

// One hex's energy, summed over its samples, and what the solver watches: the least
// det J, and how many samples have a normalised determinant (the scaled Jacobian's sample)
// not above `floor` — decided without a square root, as !(d > 0 && d² > floor² |a|²|b|²|c|²).
struct HexEnergy {
  double energy = 0;
  double minDet = 0;
  int samplesAtOrBelowFloor = 0;
};
// `corners` in VTK order, `invScale` = 1 / s; `gradient` (when not null) is overwritten
// with d(energy)/d(corner position).
HexEnergy hexEnergy(const std::array<kernel::Vec3, 8>& corners, double invScale, double eps, double theta,
                    double floor, std::array<kernel::Vec3, 8>* gradient);

}  // namespace hexforge::operators::untangle
