#pragma once
// What the viewport and the Target dock show of feature curves, without Qt or GL:
//  - each target's sharp curves at the angle the GUI draws (kDrawnFeatureAngle), computed
//    once per triangle blob (digest) and kept — spatial::sharpFeatures of a 1M-triangle
//    target takes ~0.3 s, so never per frame or per mesh edit; the dihedral angles do not
//    change with a placement (scale, rotation, translation), so one computation serves
//    every placement of the blob;
//  - a curve's line vertex data (placed points, as segments), rebuilt only when the
//    target's triangles or placement change (TargetBufferBook's rule);
//  - the colours: one per curve from a fixed palette, and a pairing in its curve's colour,
//    so the curve on the target and the hex vertices it is paired with match;
//  - the hex surface edges between a pairing's vertices, to draw them in that colour.

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/targets.hpp"
#include "hexforge/spatial/sharp_features.hpp"

namespace hexforge::gui {

// The angle (degrees) of the curves the GUI draws and lists: core.feature-pair's default.
inline constexpr double kDrawnFeatureAngle = 30;

// The sharp curves of each target blob (by digest), computed on first use.
class FeatureCurveCache {
 public:
  // The target's curves at kDrawnFeatureAngle (none without a surface).
  std::shared_ptr<const spatial::SharpFeatures> features(const kernel::Target& target);
  // Forgets the blobs none of `targets` shows (a removed target's, after it is gone).
  void retain(const std::vector<kernel::Target>& targets);
  std::size_t computations() const { return computations_; }  // sharpFeatures calls (tests)

 private:
  std::map<kernel::BlobDigest, std::shared_ptr<const spatial::SharpFeatures>> byDigest_;
  std::size_t computations_ = 0;
};

// One target's curves as GL_LINES vertex data: xyz floats of segment ends (the placement
// applied in double, then rounded), curve by curve; curve c is `ranges[c]` (first vertex,
// vertex count), so each curve can be drawn in its own colour from one buffer.
struct FeatureLineData {
  std::vector<float> positions;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;
};
FeatureLineData featureLineData(const kernel::Target& target, const spatial::SharpFeatures& features);

// The fixed palette (RGB): distinct hues that read over the grey mesh and a blue target.
std::array<std::uint8_t, 3> featurePaletteColour(std::size_t index);

// Curve colours across the targets of a state: the curves are numbered in the targets'
// order, then by index, and take the palette in that order; a pairing takes its curve's
// colour (a pairing at another angle than the drawn one, whose curve is not drawn, takes
// the palette after the last curve, by its place among the pairings).
class FeatureColours {
 public:
  FeatureColours() = default;
  FeatureColours(const std::vector<kernel::Target>& targets, FeatureCurveCache& cache);
  std::size_t curve(std::uint32_t target, std::size_t index) const;  // a palette index
  std::size_t pairing(const std::vector<kernel::Target>& targets, const std::vector<kernel::FeaturePair>& pairs,
                      std::size_t which) const;

 private:
  std::map<std::uint32_t, std::size_t> firstOf_;  // target id → its curve 0's number
  std::size_t total_ = 0;
};

// The edges of `surface` faces (default: the boundary faces of live hexes) whose two ends
// are both among `vertices` (ascending): what is drawn between a pairing's vertices.
std::vector<std::pair<kernel::VertexId, kernel::VertexId>> edgesAmong(
    const kernel::Mesh& mesh, const std::vector<kernel::VertexId>& vertices,
    const std::function<bool(kernel::FaceRef)>& surface = {});

}  // namespace hexforge::gui
