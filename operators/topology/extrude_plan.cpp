#include "topology/extrude_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string>

#include "common/face_geometry.hpp"
#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

using Quad = std::array<VertexId, 4>;

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void refuse(const std::string& why) { throw KernelError("core.extrude: " + why); }

int slotOf(const Quad& q, VertexId v) {
  for (int k = 0; k < 4; ++k)
    if (q[k] == v) return k;
  return -1;
}
bool contains(const Quad& q, VertexId v) { return slotOf(q, v) >= 0; }

// The neighbour of v in quad q that is not `other`.
VertexId neighbourBesides(const Quad& q, VertexId v, VertexId other) {
  const int k = slotOf(q, v);
  const VertexId next = q[(k + 1) & 3];
  return next != other ? next : q[(k + 3) & 3];
}

std::vector<VertexId> common(const Quad& a, const Quad& b) {
  std::vector<VertexId> out;
  for (VertexId v : a)
    if (contains(b, v)) out.push_back(v);
  return out;
}

enum class Fold { Flat, Concave, Convex };

struct Adjacent {
  std::size_t i, j;
  VertexId a, b;  // the shared edge
  Fold fold;
};

struct Faces {
  std::vector<FaceRef> refs;
  std::vector<Quad> quads;
  std::vector<Vec3> normals, centroids;
  std::vector<Adjacent> pairs;
};

Faces gather(const Mesh& mesh, const std::vector<FaceRef>& selected) {
  Faces f;
  f.refs = selected;
  std::vector<FaceRef> sorted = selected;
  std::sort(sorted.begin(), sorted.end(), [](const FaceRef& x, const FaceRef& y) {
    return x.hex != y.hex ? x.hex < y.hex : x.face < y.face;
  });
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k] == sorted[k - 1]) refuse("face " + faceName(sorted[k]) + " is selected twice");
  for (const FaceRef& r : selected) {
    if (!mesh.isBoundaryFace(r))
      refuse("face " + faceName(r) + " is interior: only boundary faces can be extruded");
    f.quads.push_back(mesh.faceVertices(r));
    f.normals.push_back(faceNormal(mesh, r));
    f.centroids.push_back(faceCentroid(mesh, r));
    if (f.normals.back().isZero())
      refuse("face " + faceName(r) + " has no area, so it has no direction to extrude along");
  }
  // Edge-adjacent pairs: the boundary edges two selected faces share.
  std::map<std::pair<VertexId, VertexId>, std::vector<std::size_t>> byEdge;
  for (std::size_t i = 0; i < f.quads.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      const VertexId a = f.quads[i][k], b = f.quads[i][(k + 1) & 3];
      byEdge[{std::min(a, b), std::max(a, b)}].push_back(i);
    }
  const double flatCos = std::cos(kFlatAngleDegrees * kPi / 180.0);
  for (const auto& [edge, list] : byEdge)
    for (std::size_t x = 0; x < list.size(); ++x)
      for (std::size_t y = x + 1; y < list.size(); ++y) {
        const std::size_t i = list[x], j = list[y];
        Fold fold = Fold::Flat;
        if (f.normals[i].dot(f.normals[j]) < flatCos) {
          // Concave when each face lies on the outer side of the other (they look at
          // each other across a notch).
          const Vec3 d = f.centroids[j] - f.centroids[i];
          fold = d.dot(f.normals[i]) - d.dot(f.normals[j]) > 0 ? Fold::Concave : Fold::Convex;
        }
        f.pairs.push_back({i, j, edge.first, edge.second, fold});
      }
  return f;
}

void requireEdgeConnected(const Faces& f) {
  std::vector<std::size_t> parent(f.refs.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Adjacent& p : f.pairs) parent[find(p.i)] = find(p.j);
  for (std::size_t i = 1; i < f.refs.size(); ++i)
    if (find(i) != find(0))
      refuse("faces " + faceName(f.refs[0]) + " and " + faceName(f.refs[i]) +
             " are not edge-connected; extrude each edge-connected group of faces on its own");
}

double defaultLength(const Mesh& mesh, const Faces& f, double distance) {
  if (distance > 0) return distance;
  double sum = 0;
  for (const FaceRef& r : f.refs) sum += averageEdgeLength(mesh, r);
  return sum / double(f.refs.size());
}

std::size_t addNew(ExtrudePlan& plan, const Vec3& p) {
  plan.vertices.push_back({kNone, p});
  return plan.vertices.size() - 1;
}
std::size_t addExisting(ExtrudePlan& plan, const Mesh& mesh, VertexId v) {
  plan.vertices.push_back({v, mesh.position(v)});
  return plan.vertices.size() - 1;
}

// One hex per face along its own normal.
void planSeparate(ExtrudePlan& plan, const Mesh& mesh, const Faces& f, double distance) {
  for (std::size_t i = 0; i < f.refs.size(); ++i) {
    const double d = distance > 0 ? distance : averageEdgeLength(mesh, f.refs[i]);
    PlannedHex h{f.refs[i], {}, {f.refs[i].hex}};
    for (int k = 0; k < 4; ++k) h.top[k] = addNew(plan, mesh.position(f.quads[i][k]) + d * f.normals[i]);
    plan.hexes.push_back(std::move(h));
  }
}

// One layer sharing its new vertices; each moves along the mean normal of its selected
// faces, lengthened so its distance to each face's plane stays about `d`.
void planPatch(ExtrudePlan& plan, const Mesh& mesh, const Faces& f, double d) {
  std::map<VertexId, std::vector<std::size_t>> facesAt;
  for (std::size_t i = 0; i < f.quads.size(); ++i)
    for (VertexId v : f.quads[i]) facesAt[v].push_back(i);
  std::map<VertexId, std::size_t> moved;
  for (const auto& [v, list] : facesAt) {
    Vec3 m = Vec3::Zero();
    for (std::size_t i : list) m += f.normals[i];
    m.normalize();
    double cosine = 0;
    for (std::size_t i : list) cosine += m.dot(f.normals[i]);
    cosine = std::max(cosine / double(list.size()), 0.5);
    moved[v] = addNew(plan, mesh.position(v) + (d / cosine) * m);
  }
  for (std::size_t i = 0; i < f.refs.size(); ++i) {
    PlannedHex h{f.refs[i], {}, {f.refs[i].hex}};
    for (int k = 0; k < 4; ++k) h.top[k] = moved.at(f.quads[i][k]);
    plan.hexes.push_back(std::move(h));
  }
}

std::vector<HexId> sourcesOf(const Faces& f) {
  std::vector<HexId> out;
  for (const FaceRef& r : f.refs) out.push_back(r.hex);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// Two faces around a concave edge (a, b): the hex stands on the first, its top corners
// are the second face's far edge and two new corners completing the parallelograms.
void planConcaveEdge(ExtrudePlan& plan, const Mesh& mesh, const Faces& f, const Adjacent& p) {
  const Quad& base = f.quads[p.i];
  const Quad& other = f.quads[p.j];
  PlannedHex h{f.refs[p.i], {}, sourcesOf(f)};
  for (int k = 0; k < 4; ++k) {
    const VertexId v = base[k];
    if (v == p.a || v == p.b) {
      h.top[k] = addExisting(plan, mesh, neighbourBesides(other, v, v == p.a ? p.b : p.a));
    } else {
      // v's neighbour in the base on the shared edge, and that one's partner on the other face.
      const int slot = slotOf(base, v);
      const VertexId n1 = base[(slot + 1) & 3], n3 = base[(slot + 3) & 3];
      const VertexId e = (n1 == p.a || n1 == p.b) ? n1 : n3;
      const VertexId above = neighbourBesides(other, e, e == p.a ? p.b : p.a);
      h.top[k] = addNew(plan, mesh.position(v) + mesh.position(above) - mesh.position(e));
    }
  }
  plan.hexes.push_back(std::move(h));
}

// Three faces around a concave corner v: the hex stands on the first face; the corner
// opposite v is the one that completes the parallelepiped of the seven known vertices.
bool planConcaveCorner(ExtrudePlan& plan, const Mesh& mesh, const Faces& f) {
  const Quad &qi = f.quads[0], &qj = f.quads[1], &ql = f.quads[2];
  const auto ij = common(qi, qj), il = common(qi, ql), jl = common(qj, ql);
  if (ij.size() != 2 || il.size() != 2 || jl.size() != 2) return false;
  VertexId v = kNone;
  for (VertexId x : ij)
    if (contains(ql, x)) v = x;
  if (v == kNone) return false;
  auto otherOf = [v](const std::vector<VertexId>& pair) { return pair[0] == v ? pair[1] : pair[0]; };
  const VertexId xj = otherOf(ij), xl = otherOf(il), w = otherOf(jl);
  const VertexId dj = neighbourBesides(qj, xj, v), dl = neighbourBesides(ql, xl, v);
  const VertexId y = neighbourBesides(qi, xj, v);
  auto pos = [&](VertexId u) { return mesh.position(u); };
  PlannedHex h{f.refs[0], {}, sourcesOf(f)};
  for (int k = 0; k < 4; ++k) {
    const VertexId u = qi[k];
    if (u == v) h.top[k] = addExisting(plan, mesh, w);
    else if (u == xj) h.top[k] = addExisting(plan, mesh, dj);
    else if (u == xl) h.top[k] = addExisting(plan, mesh, dl);
    else h.top[k] = addNew(plan, pos(y) + pos(dj) + pos(dl) - pos(xj) - pos(xl) - pos(w) + pos(v));
  }
  plan.hexes.push_back(std::move(h));
  return true;
}

}  // namespace

const char* describe(ExtrudeCase c) {
  switch (c) {
    case ExtrudeCase::SingleFace: return "one face";
    case ExtrudeCase::SeparateFaces: return "faces at convex edges, one hex each";
    case ExtrudeCase::FlatPatch: return "a near-flat patch, one layer";
    case ExtrudeCase::ConcaveEdge: return "two faces at a concave edge, one filling hex";
    case ExtrudeCase::ConcaveCorner: return "three faces at a concave corner, one filling hex";
  }
  return "?";
}

ExtrudePlan planExtrude(const Mesh& mesh, const std::vector<FaceRef>& selected, double distance) {
  if (selected.empty()) refuse("select the boundary faces to extrude");
  const Faces f = gather(mesh, selected);
  requireEdgeConnected(f);
  ExtrudePlan plan;
  plan.length = defaultLength(mesh, f, distance);
  const std::size_t n = f.refs.size();
  auto all = [&](Fold fold) {
    return std::all_of(f.pairs.begin(), f.pairs.end(), [fold](const Adjacent& p) { return p.fold == fold; });
  };
  if (n == 1) {
    plan.kind = ExtrudeCase::SingleFace;
    planSeparate(plan, mesh, f, distance);
  } else if (all(Fold::Flat)) {
    plan.kind = ExtrudeCase::FlatPatch;
    planPatch(plan, mesh, f, plan.length);
  } else if (n == 2 && all(Fold::Concave)) {
    plan.kind = ExtrudeCase::ConcaveEdge;
    planConcaveEdge(plan, mesh, f, f.pairs.front());
  } else if (n == 3 && f.pairs.size() == 3 && all(Fold::Concave) && planConcaveCorner(plan, mesh, f)) {
    plan.kind = ExtrudeCase::ConcaveCorner;
  } else if (all(Fold::Convex)) {
    plan.kind = ExtrudeCase::SeparateFaces;
    planSeparate(plan, mesh, f, distance);
  } else {
    const auto sharp = std::find_if(f.pairs.begin(), f.pairs.end(), [](const Adjacent& p) { return p.fold != Fold::Flat; });
    refuse("faces " + faceName(f.refs[sharp->i]) + " and " + faceName(f.refs[sharp->j]) + " meet at a " +
           (sharp->fold == Fold::Concave ? "concave" : "convex") + " edge inside a selection of " +
           count(n, "face", "faces") +
           "; extrude handles one face, two or three faces around one edge or corner, faces meeting only at convex "
           "edges, or a near-flat patch — extrude the parts one at a time");
  }
  return plan;
}

}  // namespace hexforge::operators
