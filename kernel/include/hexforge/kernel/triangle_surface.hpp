#pragma once
// A triangle surface as the document holds it (a target, see targets.hpp): points and
// triangles in the file's own numbering and coordinates. Its blob encoding is exact and
// canonical (one encoding per surface), so equal surfaces have equal digests.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

struct TriangleSurface {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // indices into points
  friend bool operator==(const TriangleSurface&, const TriangleSurface&) = default;
};

inline constexpr std::string_view kTriangleSurfaceBlobKind = "triangle-surface";

// Little-endian: format byte 1, u32 point count, u32 triangle count, the points as
// 8-byte IEEE doubles (bit-exact), the corners as u32.
std::string encodeTriangleSurface(const TriangleSurface& surface);
// KernelError naming the problem for bytes that are not such an encoding (a wrong format
// byte, counts that do not match the length, a corner out of range, a non-finite point).
TriangleSurface decodeTriangleSurface(std::string_view bytes);

}  // namespace hexforge::kernel
