#pragma once
// Operator parameters and selections as values: what an event records and what a
// journal line spells. The kernel writes them as canonical JSON (sorted keys, shortest
// round-trip numbers) so the same action is always stored with the same bytes.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::kernel {

// Vec3: translations, pivots, axes, plane normals and points. Stored as a JSON array of
// three numbers, written on a command line or journal line as x,y,z.
using ParamValue = std::variant<bool, std::int64_t, double, std::string, Vec3>;
using Parameters = std::map<std::string, ParamValue>;

struct Selection {
  std::vector<HexId> hexes;
  std::vector<FaceRef> faces;
  std::vector<std::pair<VertexId, VertexId>> edges;
  std::vector<VertexId> vertices;

  bool empty() const { return hexes.empty() && faces.empty() && edges.empty() && vertices.empty(); }
  friend bool operator==(const Selection&, const Selection&) = default;
};

std::string toJson(const Parameters& params);
std::string toJson(const Selection& selection);
std::string toJson(const ParamValue& value);

}  // namespace hexforge::kernel
