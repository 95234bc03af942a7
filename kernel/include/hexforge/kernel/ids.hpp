#pragma once
// The names of mesh elements. Ids are dense 32-bit integers allocated in creation order;
// within one history lineage an id is never reused (a removed hex stays as a dead entry),
// so any event can name any element its ancestors created. See docs/kernel.md.

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products are everywhere in mesh code

namespace hexforge::kernel {

using VertexId = std::uint32_t;
using HexId = std::uint32_t;
using Vec3 = Eigen::Vector3d;

// VTK/MEDIT corner order, see hex_tables.hpp.
using HexVertices = std::array<VertexId, 8>;

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// Hex ids are bounded so that corner handles (hex * 8 + corner) fit in 32 bits.
inline constexpr std::uint32_t kMaxHexes = kNone / 8;
inline constexpr std::uint32_t kMaxVertices = kNone - 1;

// A face is named by the hex that owns it and its local face index (0..5).
struct FaceRef {
  HexId hex = kNone;
  std::uint8_t face = 0;

  friend bool operator==(const FaceRef&, const FaceRef&) = default;
  bool valid() const { return hex != kNone; }
};

// Packed (hex, local face) used inside adjacency tables.
using FaceHandle = std::uint32_t;
inline constexpr FaceHandle packFace(HexId hex, int face) { return hex * 6u + static_cast<std::uint32_t>(face); }
inline constexpr FaceRef unpackFace(FaceHandle handle) {
  return handle == kNone ? FaceRef{} : FaceRef{handle / 6u, static_cast<std::uint8_t>(handle % 6u)};
}

}  // namespace hexforge::kernel
