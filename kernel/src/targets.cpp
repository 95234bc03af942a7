#include "hexforge/kernel/targets.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/groups.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::kernel {

Vec3 Placement::apply(const Vec3& p) const {
  const auto& r = rows;
  return {r[0] * p.x() + r[1] * p.y() + r[2] * p.z() + r[3], r[4] * p.x() + r[5] * p.y() + r[6] * p.z() + r[7],
          r[8] * p.x() + r[9] * p.y() + r[10] * p.z() + r[11]};
}

Placement Placement::then(const Placement& next) const {
  // next(this(x)) = An (A x + t) + tn
  Placement out;
  const auto& a = rows;
  const auto& b = next.rows;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      out.rows[4 * i + j] = b[4 * i] * a[j] + b[4 * i + 1] * a[4 + j] + b[4 * i + 2] * a[8 + j];
    out.rows[4 * i + 3] = b[4 * i] * a[3] + b[4 * i + 1] * a[7] + b[4 * i + 2] * a[11] + b[4 * i + 3];
  }
  return out;
}

bool Placement::isIdentity() const { return *this == Placement{}; }

double Placement::determinant() const {
  const auto& r = rows;
  return r[0] * (r[5] * r[10] - r[6] * r[9]) - r[1] * (r[4] * r[10] - r[6] * r[8]) + r[2] * (r[4] * r[9] - r[5] * r[8]);
}

std::vector<Vec3> Target::placedPoints() const {
  if (!surface) return {};
  if (placement.isIdentity()) return surface->points;
  std::vector<Vec3> out;
  out.reserve(surface->points.size());
  for (const Vec3& p : surface->points) out.push_back(placement.apply(p));
  return out;
}

std::string targetRecordKey(std::uint32_t id) { return "target/" + std::to_string(id); }

std::string targetRecordValue(std::string_view name, const BlobDigest& surface, const Placement& placement) {
  std::string out(name);
  out += '\n';
  out += toHex(surface);
  out += '\n';
  char buffer[32];
  for (std::size_t i = 0; i < placement.rows.size(); ++i) {
    // Shortest text that reads back as the same double: the record is exact.
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, placement.rows[i]);
    (void)ec;
    if (i > 0) out += ' ';
    out.append(buffer, end);
  }
  return out;
}

namespace {

const Target& existing(const Transaction& tx, std::uint32_t id) {
  const Target* t = tx.state().target(id);
  if (!t) throw KernelError("there is no target " + std::to_string(id));
  return *t;
}

void requirePlacement(const Placement& placement) {
  for (double v : placement.rows)
    if (!std::isfinite(v)) throw KernelError("a target's placement must be finite");
  if (!(placement.determinant() > 0))
    throw KernelError("a target's placement may not mirror or flatten it (its determinant is " +
                      std::to_string(placement.determinant()) + "); use a rotation, a translation and a positive scale");
}

}  // namespace

std::uint32_t addTarget(Transaction& tx, std::string_view name, BlobPtr surface, const Placement& placement) {
  if (!surface || surface->kind != kTriangleSurfaceBlobKind)
    throw KernelError("a target needs a triangle surface (a blob of kind " + std::string(kTriangleSurfaceBlobKind) + ")");
  if (const std::string problem = stateNameProblem("target", name); !problem.empty()) throw KernelError(problem);
  if (tx.state().findTarget(name))
    throw KernelError("a target named '" + std::string(name) + "' exists already; pick another name or remove it first");
  requirePlacement(placement);
  decodeTriangleSurface(surface->bytes);  // refuse a malformed blob before it is referred to
  const std::uint32_t id = tx.state().nextTargetId();
  tx.addBlob(surface);
  tx.setRecord(targetRecordKey(id), targetRecordValue(name, surface->digest, placement));
  return id;
}

void placeTarget(Transaction& tx, std::uint32_t id, const Placement& placement) {
  const Target& t = existing(tx, id);
  requirePlacement(placement);
  tx.setRecord(targetRecordKey(id), targetRecordValue(t.name, t.surfaceDigest, placement));
}

void removeTarget(Transaction& tx, std::uint32_t id) {
  const std::string name = existing(tx, id).name;
  for (const FeaturePair& f : std::vector<FeaturePair>(tx.state().featurePairs()))
    if (f.target == name) unpairFeature(tx, f.id);
  tx.setRecord(targetRecordKey(id), "");
}

std::string featurePairRecordKey(std::uint32_t id) { return "feature/" + std::to_string(id); }

std::string featurePairRecordValue(std::string_view target, std::uint32_t curve, double angle) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, angle);
  (void)ec;
  return std::string(target) + "\n" + std::to_string(curve) + "\n" + std::string(buffer, end);
}

std::uint32_t pairFeature(Transaction& tx, std::string_view target, std::uint32_t curve, double angle,
                          const std::vector<VertexId>& vertices) {
  if (!tx.state().findTarget(target)) throw KernelError("there is no target named '" + std::string(target) + "'");
  if (vertices.empty()) throw KernelError("a feature pairing needs hex surface vertices");
  const std::uint32_t id = tx.state().nextFeaturePairId();
  tx.setRecord(featurePairRecordKey(id), featurePairRecordValue(target, curve, angle));
  for (VertexId v : vertices) tx.addToSet(kFeatureSetBase + id, v);
  return id;
}

void unpairFeature(Transaction& tx, std::uint32_t id) {
  const auto& pairs = tx.state().featurePairs();
  if (std::none_of(pairs.begin(), pairs.end(), [&](const FeaturePair& f) { return f.id == id; }))
    throw KernelError("there is no feature pairing " + std::to_string(id));
  for (std::uint32_t v : tx.state().members(kFeatureSetBase + id)) tx.removeFromSet(kFeatureSetBase + id, v);
  tx.setRecord(featurePairRecordKey(id), "");
}

}  // namespace hexforge::kernel
