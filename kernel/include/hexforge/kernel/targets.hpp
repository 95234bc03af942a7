#pragma once
// Target surfaces as document state (docs/targets.md): a target is the record
// "target/<id>" → its name, the digest of its triangles' blob and its placement (an
// affine map from the file's coordinates to the model's). Events add one (the blob comes
// with the event's delta), move it (a new placement) or remove it; the triangles are held
// and stored once however often they are referred to.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/blob.hpp"
#include "hexforge/kernel/ids.hpp"
#include "hexforge/kernel/triangle_surface.hpp"

namespace hexforge::kernel {

class Transaction;

// x' = A x + t, row-major [A | t] (3 × 4).
struct Placement {
  std::array<double, 12> rows{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  Vec3 apply(const Vec3& p) const;
  // This placement followed by `next`.
  Placement then(const Placement& next) const;
  bool isIdentity() const;
  double determinant() const;  // of A; a placement must keep it > 0 (no mirror, no collapse)
  friend bool operator==(const Placement&, const Placement&) = default;
};

struct Target {
  std::uint32_t id = 0;
  std::string name;
  BlobDigest surfaceDigest{};
  Placement placement;
  std::shared_ptr<const TriangleSurface> surface;  // in the file's coordinates
  // The points where the model sees them (placement applied), in the surface's order.
  std::vector<Vec3> placedPoints() const;
};

std::string targetRecordKey(std::uint32_t id);  // "target/<id>"
// The record's value: name, digest (hex) and the 12 numbers of the placement, one line
// each part; numbers in shortest round-trip form, so the record is exact.
std::string targetRecordValue(std::string_view name, const BlobDigest& surface, const Placement& placement);

// A sharp feature curve of a target paired with vertices of the hex surface (HexBox
// §3.2.2): record "feature/<id>" → the target's name, the curve's index among the target's
// sharp features at `angle` degrees (spatial/sharp_features.hpp), and the angle; the hex
// vertices are element set kFeatureSetBase + id. The projection holds them on the curve.
inline constexpr std::uint32_t kFeatureSetBase = 0x40000000u;  // above every group's set id
struct FeaturePair {
  std::uint32_t id = 0;
  std::string target;
  std::uint32_t curve = 0;
  double angle = 30;
  std::uint32_t vertexSet() const { return kFeatureSetBase + id; }
};
std::string featurePairRecordKey(std::uint32_t id);  // "feature/<id>"
std::string featurePairRecordValue(std::string_view target, std::uint32_t curve, double angle);

// ---- what a transaction does with targets (operators/targets) ----
// A new target showing `surface` (a blob of kind triangle-surface): KernelError for a bad
// or taken name, or a blob that is not a triangle surface. Returns its id.
std::uint32_t addTarget(Transaction& tx, std::string_view name, BlobPtr surface, const Placement& placement = {});
void placeTarget(Transaction& tx, std::uint32_t target, const Placement& placement);
// Also ends the target's feature pairings (they name it).
void removeTarget(Transaction& tx, std::uint32_t target);
// A new pairing of `vertices` (hex surface vertex ids) with curve `curve` of `target`.
std::uint32_t pairFeature(Transaction& tx, std::string_view target, std::uint32_t curve, double angle,
                          const std::vector<VertexId>& vertices);
void unpairFeature(Transaction& tx, std::uint32_t pair);

}  // namespace hexforge::kernel
