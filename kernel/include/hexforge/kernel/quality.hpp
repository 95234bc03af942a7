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

// Unnormalised corner determinants (triple products of the corner frame edges).
std::array<double, 8> cornerDeterminants(const std::array<Vec3, 8>& corners);

// True when every corner determinant is strictly positive (the orientation invariant).
bool cornersPositive(const std::array<Vec3, 8>& corners);

}  // namespace hexforge::kernel
