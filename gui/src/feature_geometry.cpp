#include "hexforge/gui/feature_geometry.hpp"

#include <algorithm>
#include <set>

namespace hexforge::gui {

using namespace hexforge::kernel;

std::shared_ptr<const spatial::SharpFeatures> FeatureCurveCache::features(const Target& target) {
  if (!target.surface) return std::make_shared<const spatial::SharpFeatures>();
  auto& held = byDigest_[target.surfaceDigest];
  if (!held) {
    held = std::make_shared<const spatial::SharpFeatures>(spatial::sharpFeatures(*target.surface, kDrawnFeatureAngle));
    ++computations_;
  }
  return held;
}

void FeatureCurveCache::retain(const std::vector<Target>& targets) {
  std::set<BlobDigest> shown;
  for (const Target& t : targets) shown.insert(t.surfaceDigest);
  std::erase_if(byDigest_, [&](const auto& entry) { return !shown.count(entry.first); });
}

FeatureLineData featureLineData(const Target& target, const spatial::SharpFeatures& features) {
  FeatureLineData out;
  if (!target.surface) return out;
  const std::vector<Vec3>& points = target.surface->points;
  auto push = [&](std::uint32_t i) {
    const Vec3 q = target.placement.apply(points[i]);
    out.positions.push_back(float(q.x()));
    out.positions.push_back(float(q.y()));
    out.positions.push_back(float(q.z()));
  };
  for (const spatial::FeatureCurve& c : features.curves) {
    const std::uint32_t first = std::uint32_t(out.positions.size() / 3);
    const std::size_t n = c.points.size();
    const std::size_t segments = c.closed ? n : (n > 0 ? n - 1 : 0);
    for (std::size_t s = 0; s < segments; ++s) {
      push(c.points[s]);
      push(c.points[(s + 1) % n]);
    }
    out.ranges.emplace_back(first, std::uint32_t(out.positions.size() / 3) - first);
  }
  return out;
}

std::array<std::uint8_t, 3> featurePaletteColour(std::size_t index) {
  // Saturated, mutually distinct, none close to the selection's orange (255, 140, 25),
  // the hover's yellow or the default target blue.
  static constexpr std::array<std::array<std::uint8_t, 3>, 10> palette = {{
      {230, 25, 75},   // red
      {60, 180, 75},   // green
      {145, 30, 180},  // purple
      {0, 130, 200},   // blue
      {240, 50, 230},  // magenta
      {0, 160, 160},   // teal
      {128, 0, 0},     // maroon
      {110, 110, 0},   // olive
      {0, 0, 128},     // navy
      {170, 110, 40},  // brown
  }};
  return palette[index % palette.size()];
}

FeatureColours::FeatureColours(const std::vector<Target>& targets, FeatureCurveCache& cache) {
  for (const Target& t : targets) {
    firstOf_[t.id] = total_;
    total_ += cache.features(t)->curves.size();
  }
}

std::size_t FeatureColours::curve(std::uint32_t target, std::size_t index) const {
  auto it = firstOf_.find(target);
  return (it == firstOf_.end() ? total_ : it->second) + index;
}

std::size_t FeatureColours::pairing(const std::vector<Target>& targets, const std::vector<FeaturePair>& pairs,
                                    std::size_t which) const {
  const FeaturePair& p = pairs.at(which);
  if (p.angle == kDrawnFeatureAngle)
    for (const Target& t : targets)
      if (t.name == p.target) return curve(t.id, p.curve);
  return total_ + which;
}

std::vector<std::pair<VertexId, VertexId>> edgesAmong(const Mesh& mesh, const std::vector<VertexId>& vertices,
                                                      const std::function<bool(FaceRef)>& surface) {
  std::vector<std::pair<VertexId, VertexId>> out;
  auto among = [&](VertexId v) { return std::binary_search(vertices.begin(), vertices.end(), v); };
  for (VertexId v : vertices) {
    if (!mesh.isVertexLive(v)) continue;
    for (HexId h : mesh.hexesAroundVertex(v)) {
      if (!mesh.isLive(h)) continue;
      for (int k = 0; k < 6; ++k) {
        const FaceRef f{h, std::uint8_t(k)};
        const auto q = mesh.faceVertices(f);
        const auto at = std::find(q.begin(), q.end(), v);
        if (at == q.end() || !(surface ? surface(f) : mesh.isBoundaryFace(f))) continue;
        const int i = int(at - q.begin());
        // Each edge from its smaller end only (the sort below merges the faces' copies).
        for (VertexId w : {q[(i + 1) % 4], q[(i + 3) % 4]})
          if (w > v && among(w)) out.emplace_back(v, w);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace hexforge::gui
