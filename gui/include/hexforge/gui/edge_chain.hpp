#pragma once
// Chains of sharp edges on a quad surface (the hex mesh's shown quads), for pairing them
// with a target's feature curve. A surface edge is sharp when its two surface faces meet
// at more than `angleDegrees` (their normals differ by more), or when it is not shared by
// exactly two surface faces (an open or non-manifold edge): the rule of the target's sharp
// features (spatial/sharp_features.hpp).
//
// From a picked sharp edge the chain goes on through each end vertex along the next sharp
// edge there, and where several leave a vertex (a box's corner: the other rim edge and the
// vertical one) it takes the one that bounds the same smooth patch as the clicked face —
// the first sharp edge met turning round the vertex on the clicked face's side. So a click
// on a box's top face near its rim selects the whole rim square (the crease a cylinder's
// rim circle pairs with, HexBox's cube-onto-cylinder), and a click on the front face near
// the same edge selects the front face's border instead. The chain ends where it closes,
// where no other sharp edge leaves a vertex (the crease fades out), or before an edge it
// already holds. Qt-free, for the GUI and its tests.

#include <functional>
#include <utility>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::gui {

using SurfacePredicate = std::function<bool(kernel::FaceRef)>;

struct EdgeChain {
  // Each as (smaller id, larger id) — Selection.edges' form — in order along the chain,
  // from one end to the other (the picked edge somewhere between them).
  std::vector<std::pair<kernel::VertexId, kernel::VertexId>> edges;
  bool closed = false;  // it came back to the picked edge (a loop such as a box's rim)
};

// `face`: the clicked face, holding edge (a, b) (the hit's face); another face or kNone
// hex: one of the edge's surface faces. `surface`: which faces make the surface (the
// shown quads with a clip); by default the boundary faces of live hexes. An edge on no
// surface face gives an empty chain; a picked edge that is not sharp, itself alone.
EdgeChain sharpEdgeChain(const kernel::Mesh& mesh, kernel::FaceRef face, kernel::VertexId a, kernel::VertexId b,
                         double angleDegrees = 30, const SurfacePredicate& surface = {});

// Whether (a, b) is a sharp surface edge by the rule above (false when on no surface face).
bool isSharpSurfaceEdge(const kernel::Mesh& mesh, kernel::VertexId a, kernel::VertexId b,
                        double angleDegrees = 30, const SurfacePredicate& surface = {});

}  // namespace hexforge::gui
