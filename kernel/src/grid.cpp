#include "hexforge/kernel/grid.hpp"

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/huge_pages.hpp"

namespace hexforge::kernel {

HexSoup makeGrid(int nx, int ny, int nz, double spacing) {
  if (nx < 1 || ny < 1 || nz < 1) throw KernelError("grid dimensions must be at least 1");
  HexSoup soup;
  const std::size_t px = nx + 1, py = ny + 1, pz = nz + 1;
  reserveHuge(soup.points, px * py * pz);
  for (std::size_t k = 0; k < pz; ++k)
    for (std::size_t j = 0; j < py; ++j)
      for (std::size_t i = 0; i < px; ++i) soup.points.emplace_back(i * spacing, j * spacing, k * spacing);
  auto id = [&](int i, int j, int k) { return gridVertexId(nx, ny, i, j, k); };
  reserveHuge(soup.hexes, std::size_t(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        soup.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
                              id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return soup;
}

}  // namespace hexforge::kernel
