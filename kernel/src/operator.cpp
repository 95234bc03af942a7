#include "hexforge/kernel/operator.hpp"

#include <cmath>
#include <set>
#include <string>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "hexforge/kernel/text.hpp"

namespace hexforge::kernel {

namespace {

const char* typeName(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "a boolean";
    case ParamType::Int: return "an integer";
    case ParamType::Real: return "a number";
    case ParamType::String: return "a string";
    case ParamType::Vec3: return "a vector x,y,z";
  }
  return "?";
}

std::string valueText(const ParamValue& v) { return toJson(v); }

ParamValue coerce(const OperatorDeclaration& decl, const ParamDeclaration& p, const ParamValue& v) {
  const std::string where = decl.id + ": parameter '" + p.name + "'";
  switch (p.type) {
    case ParamType::Bool:
      if (std::holds_alternative<bool>(v)) return v;
      break;
    case ParamType::Int:
      if (std::holds_alternative<std::int64_t>(v)) return v;
      break;
    case ParamType::Real:
      if (const auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
      if (const auto* d = std::get_if<double>(&v)) {
        if (!std::isfinite(*d)) throw KernelError(where + " must be a finite number");
        return v;
      }
      break;
    case ParamType::String:
      if (std::holds_alternative<std::string>(v)) return v;
      break;
    case ParamType::Vec3:
      if (const auto* p = std::get_if<Vec3>(&v)) {
        if (!p->allFinite()) throw KernelError(where + " must have finite components");
        return v;
      }
      break;
  }
  throw KernelError(where + " must be " + typeName(p.type) + ", got " + valueText(v));
}

}  // namespace

BlobPtr OperatorInput::file(std::string_view parameter) const {
  for (const auto& [name, blob] : files)
    if (name == parameter) return blob;
  return nullptr;
}

std::vector<NamedFile> namedFiles(const OperatorDeclaration& declaration, const Parameters& parameters) {
  std::vector<NamedFile> out;
  for (const ParamDeclaration& p : declaration.parameters) {
    if (p.fileKind.empty()) continue;
    const auto it = parameters.find(p.name);
    if (it == parameters.end()) continue;
    if (const auto* name = std::get_if<std::string>(&it->second); name && !name->empty())
      out.push_back({.parameter = p.name, .kind = p.fileKind, .name = *name});
  }
  return out;
}

std::string describeSelectionKinds(unsigned kinds) {
  std::string out;
  auto add = [&](unsigned flag, const char* name) {
    if (kinds & flag) out += (out.empty() ? "" : " or ") + std::string(name);
  };
  add(kSelectHexes, "hexes");
  add(kSelectBoundaryFaces, "boundary faces");
  add(kSelectFaces, "faces");
  add(kSelectEdges, "edges");
  add(kSelectVertices, "vertices");
  return out.empty() ? "nothing" : out;
}

Parameters completeParameters(const OperatorDeclaration& decl, const Parameters& given) {
  Parameters out;
  std::set<std::string> known;
  for (const auto& p : decl.parameters) {
    known.insert(p.name);
    auto it = given.find(p.name);
    ParamValue v = coerce(decl, p, it == given.end() ? p.defaultValue : it->second);
    const std::string where = decl.id + ": parameter '" + p.name + "'";
    if (p.type == ParamType::Int || p.type == ParamType::Real) {
      const double x = p.type == ParamType::Int ? double(std::get<std::int64_t>(v)) : std::get<double>(v);
      if (p.min && x < *p.min) throw KernelError(where + " = " + valueText(v) + " is below its minimum " + valueText(*p.min));
      if (p.max && x > *p.max) throw KernelError(where + " = " + valueText(v) + " is above its maximum " + valueText(*p.max));
    }
    if (p.type == ParamType::Vec3) {
      const Vec3& x = std::get<Vec3>(v);
      static constexpr const char* kAxis[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        if (p.min && x[k] < *p.min)
          throw KernelError(where + " = " + valueText(v) + ": its " + kAxis[k] + " is below the minimum " + valueText(*p.min));
        if (p.max && x[k] > *p.max)
          throw KernelError(where + " = " + valueText(v) + ": its " + kAxis[k] + " is above the maximum " + valueText(*p.max));
      }
    }
    if (p.type == ParamType::String && !isValidUtf8(std::get<std::string>(v)))
      throw KernelError(where + " is not valid UTF-8 text");
    if (p.type == ParamType::String && !p.choices.empty()) {
      bool ok = false;
      std::string list;
      for (const auto& c : p.choices) ok = ok || c == std::get<std::string>(v), list += (list.empty() ? "" : ", ") + c;
      if (!ok) throw KernelError(where + " must be one of " + list + ", got " + valueText(v));
    }
    out[p.name] = std::move(v);
  }
  for (const auto& [name, value] : given)
    if (!known.count(name)) {
      std::string list;
      for (const auto& p : decl.parameters) list += (list.empty() ? "" : ", ") + p.name;
      throw KernelError(decl.id + " has no parameter '" + name + "'" +
                        (list.empty() ? " (it takes none)" : " (its parameters: " + list + ")"));
    }
  return out;
}

Selection liveSubset(const Selection& s, const Mesh& mesh, bool boundaryFaces) {
  Selection out;
  for (HexId h : s.hexes)
    if (mesh.hasHex(h) && mesh.isLive(h)) out.hexes.push_back(h);
  for (const FaceRef& f : s.faces)
    if (mesh.hasHex(f.hex) && mesh.isLive(f.hex) && f.face <= 5 && (!boundaryFaces || mesh.isBoundaryFace(f)))
      out.faces.push_back(f);
  for (const auto& [u, v] : s.edges)
    if (u < mesh.vertexCount() && v < mesh.vertexCount() && !mesh.hexesAroundEdge(u, v).empty()) out.edges.push_back({u, v});
  for (VertexId v : s.vertices)
    if (v < mesh.vertexCount() && mesh.isVertexLive(v)) out.vertices.push_back(v);
  return out;
}

void validateSelection(const OperatorDeclaration& decl, const Selection& s, const Mesh& mesh) {
  const unsigned a = decl.accepts;
  auto refuse = [&](std::size_t n, const char* what) {
    throw KernelError(decl.id + " works on " + describeSelectionKinds(a) + "; the selection has " + std::to_string(n) +
                      " " + what);
  };
  if (!s.hexes.empty() && !(a & kSelectHexes)) refuse(s.hexes.size(), "hexes");
  if (!s.faces.empty() && !(a & (kSelectFaces | kSelectBoundaryFaces))) refuse(s.faces.size(), "faces");
  if (!s.edges.empty() && !(a & kSelectEdges)) refuse(s.edges.size(), "edges");
  if (!s.vertices.empty() && !(a & kSelectVertices)) refuse(s.vertices.size(), "vertices");
  if (decl.selectionRequired && s.empty())
    throw KernelError(decl.id + " needs a selection of " + describeSelectionKinds(a));
  for (HexId h : s.hexes)
    if (!mesh.isLive(h)) throw KernelError("hex " + std::to_string(h) + " is not in the current mesh");
  for (const FaceRef& f : s.faces) {
    const std::string name = "face " + std::to_string(f.hex) + ":" + std::to_string(int(f.face));
    if (!mesh.isLive(f.hex) || f.face > 5) throw KernelError(name + " is not in the current mesh");
    if (!(a & kSelectFaces) && !mesh.isBoundaryFace(f))
      throw KernelError(name + " is an interior face; " + decl.id + " works on boundary faces");
  }
  for (const auto& [u, v] : s.edges)
    if (mesh.hexesAroundEdge(u, v).empty())
      throw KernelError("edge " + std::to_string(u) + "-" + std::to_string(v) + " is not in the current mesh");
  for (VertexId v : s.vertices)
    if (!mesh.isVertexLive(v)) throw KernelError("vertex " + std::to_string(v) + " is not in the current mesh");
}

std::optional<WorkEstimate> Operator::estimate(const OperatorInput&, const Mesh&) const { return std::nullopt; }

}  // namespace hexforge::kernel
