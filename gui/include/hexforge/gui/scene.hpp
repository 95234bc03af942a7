#pragma once
// What the viewport shows of one mesh, without Qt or GL: the surface slots, the BVH
// over them for picking, and the vertex data for the GPU, all three kept in step from
// each change's deltas. The offscreen renderer, the window and the benchmarks share it.

#include <functional>
#include <vector>

#include "hexforge/gui/surface_geometry.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/spatial/boundary_surface.hpp"
#include "hexforge/spatial/surface_bvh.hpp"

namespace hexforge::gui {

using Vec3 = kernel::Vec3;

// The group whose colour a shown face takes: the first side set holding the face, else the
// first block holding its hex (side sets first: the faces where boundary conditions go
// show); 0 for none.
std::uint32_t groupTint(const kernel::DocumentState& state, kernel::FaceRef face);

class Scene {
 public:
  explicit Scene(const kernel::Mesh& mesh, spatial::Clip clip = {});

  // A change touching more than 1/kRebuildFraction of the mesh is shown by rebuilding
  // the surface, vertex data and BVH wholesale: patching element by element costs far
  // more then (1M-hex global refinement: 13.5 s patched, 0.22 s rebuilt).
  static constexpr std::size_t kRebuildFraction = 32;
  static bool wantsRebuild(const kernel::Mesh& mesh, const std::vector<const kernel::Delta*>& deltas);
  // Wholesale rebuilds so far (construction excluded): tests and benchmarks.
  std::size_t rebuilds() const { return rebuilds_; }

  const kernel::Mesh& mesh() const { return surface_.mesh(); }
  const spatial::BoundarySurface& surface() const { return surface_; }
  const spatial::SurfaceBvh& bvh() const { return bvh_; }
  SurfaceGeometry& geometry() { return geometry_; }

  // After the mesh applied or reverted these deltas (one document change).
  void update(const std::vector<const kernel::Delta*>& deltas);
  // The events' deltas of one change, in order.
  void update(const kernel::Change& change);

  void setClip(spatial::Clip clip);

  // The group colour each shown face takes (a group id, 0: none), asked for every slot a
  // change touches; retint() asks again for all (the groups changed, not the mesh).
  using FaceTint = std::function<std::uint32_t(kernel::FaceRef)>;
  void setTint(FaceTint tint);
  void retint();

  // Marks the slots showing these faces, or faces of these hexes, as selected.
  void setSelectedFaces(const std::vector<kernel::FaceRef>& faces, const std::vector<kernel::HexId>& hexes);

  // Bounding box of the live vertices.
  void bounds(Vec3& lo, Vec3& hi) const;

 private:
  void reapplySelection();
  void rebuild();
  void tint(const std::vector<std::uint32_t>& slots);

  spatial::BoundarySurface surface_;
  spatial::SurfaceBvh bvh_;
  SurfaceGeometry geometry_;
  std::vector<kernel::FaceRef> selectedFaces_;
  std::vector<kernel::HexId> selectedHexes_;
  std::vector<std::uint32_t> flaggedSlots_;
  FaceTint tint_;
  std::size_t rebuilds_ = 0;
};

}  // namespace hexforge::gui
