#pragma once
// What an extrusion will build, decided from the selected boundary faces before anything
// changes (so a refusal leaves the document untouched):
//  - one face: a hex along its normal;
//  - faces around one edge (2) or one corner (3) in a concave configuration: one hex
//    filling the notch, made of the faces' vertices and the missing corner(s), which
//    complete the parallelepiped (exact for a notch in a grid);
//  - faces meeting only at convex edges: one separate hex per face;
//  - an edge-connected near-flat patch (adjacent normals within kFlatAngleDegrees): one
//    layer, the hexes sharing their new vertices, each moved along the normals averaged
//    over its selected faces, scaled so the layer keeps the requested thickness.
// Anything else (a patch with a sharp fold inside, faces that are not edge-connected) is
// refused with the reason.

#include <array>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::operators {

inline constexpr double kFlatAngleDegrees = 30.0;

enum class ExtrudeCase { SingleFace, SeparateFaces, FlatPatch, ConcaveEdge, ConcaveCorner };
const char* describe(ExtrudeCase c);

struct PlannedVertex {
  kernel::VertexId existing = kernel::kNone;  // kNone: a new vertex at `position`
  kernel::Vec3 position = kernel::Vec3::Zero();
};

struct PlannedHex {
  kernel::FaceRef base;                 // the face it stands on (its corners 0-3)
  std::array<std::size_t, 4> top{};     // indices into ExtrudePlan::vertices, above base corners 0-3
  std::vector<kernel::HexId> sources;   // hexes whose selected faces it was built from
};

struct ExtrudePlan {
  ExtrudeCase kind = ExtrudeCase::SingleFace;
  std::vector<PlannedVertex> vertices;
  std::vector<PlannedHex> hexes;
  double length = 0;  // the extrusion's length scale (for snapping tolerances)
};

// `distance` > 0: the thickness; 0: the faces' average edge length. Throws KernelError
// naming the faces when the selection is not one of the cases above.
ExtrudePlan planExtrude(const kernel::Mesh& mesh, const std::vector<kernel::FaceRef>& faces, double distance);

}  // namespace hexforge::operators
