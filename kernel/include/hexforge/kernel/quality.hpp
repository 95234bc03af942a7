#pragma once
// Element quality. The scaled Jacobian follows Verdict's hex definition: the minimum,
// over the 8 corners and the centre, of the determinant of the three normalised edge
// (or principal axis) vectors. +1 for a cube, negative when inverted.

#include <array>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

class Mesh;

double scaledJacobian(const std::array<Vec3, 8>& corners);
double scaledJacobian(const Mesh& mesh, HexId hex);

// The same decision as `scaledJacobian(corners) >= floor && scaledJacobian(corners) > 0`
// for finite corners, for less: a sample clearly above or below the floor (its squared
// determinant against floor² times its vectors' squared lengths, with a relative margin of
// 1e-9 for rounding) needs no square root or division; only one within the margin is
// normalised as scaledJacobian does it.
bool scaledJacobianAtLeast(const std::array<Vec3, 8>& corners, double floor);
// That test on the samples `corner` takes part in — the centre, the corner and its three
// frame neighbours, the only ones a move of that corner changes. For a line search: when
// all samples passed before the move, they all pass after it exactly when these do.
bool samplesAtCornerAtLeast(const std::array<Vec3, 8>& corners, int corner, double floor);

// Unnormalised corner determinants (triple products of the corner frame edges).
std::array<double, 8> cornerDeterminants(const std::array<Vec3, 8>& corners);

// True when every corner determinant is strictly positive (the orientation invariant).
bool cornersPositive(const std::array<Vec3, 8>& corners);

}  // namespace hexforge::kernel
