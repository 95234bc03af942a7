#pragma once
// Structured grids: the default model, test fixtures and benchmark inputs.

#include "hexforge/kernel/hex_soup.hpp"

namespace hexforge::kernel {

// nx × ny × nz unit-spaced hexes scaled by `spacing`, origin at 0. Vertex (i,j,k) gets
// id i + (nx+1)(j + (ny+1)k); hex (i,j,k) gets id i + nx(j + ny k).
HexSoup makeGrid(int nx, int ny, int nz, double spacing = 1.0);
// The id makeGrid gives vertex (i, j, k) of an nx × ny × … grid.
inline VertexId gridVertexId(int nx, int ny, int i, int j, int k) {
  return VertexId(i + (nx + 1) * (j + (ny + 1) * k));
}

}  // namespace hexforge::kernel
