#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "commands/commands.hpp"
#include "hexforge/kernel/interfaces.hpp"
#include "hexforge/spatial/sharp_features.hpp"
#include "hexforge/storage/project.hpp"

namespace hexforge::cli {

int runList(const ListArgs& args) {
  auto opened = storage::Project::openForReading(args.project);
  const kernel::Mesh& m = opened.document->mesh();
  // Unpaired faces split into the surface (what extrude accepts) and the two sides of
  // non-conforming interfaces, which are inside the solid.
  std::vector<std::uint8_t> interface(m.hexCount() * 6, 0);
  if (args.boundary || args.interface)
    for (const kernel::FaceRef& f : kernel::interfaceFaces(m)) interface[kernel::packFace(f.hex, f.face)] = 1;
  const auto selected = [&](kernel::FaceRef f) {
    if (!args.boundary && !args.interface) return true;
    if (!m.isBoundaryFace(f)) return false;
    return args.interface ? interface[kernel::packFace(f.hex, f.face)] != 0 : interface[kernel::packFace(f.hex, f.face)] == 0;
  };
  const kernel::DocumentState& state = opened.document->state();
  if (args.what == "groups") {
    nlohmann::json out = nlohmann::json::array();
    for (const kernel::Group& g : state.groups()) {
      const std::size_t n = state.liveMembers(g, m).size();
      if (args.json) out.push_back({{"name", g.name}, {"kind", kernel::toString(g.kind)}, {"members", n}});
      else std::cout << g.name << " " << kernel::toString(g.kind) << " " << n << "\n";
    }
    if (args.json) std::cout << out.dump() << "\n";
    return 0;
  }
  if (args.what == "targets") {
    nlohmann::json out = nlohmann::json::array();
    for (const kernel::Target& t : state.targets()) {
      const auto sharp = spatial::sharpFeatures(*t.surface, 30);
      if (args.json)
        out.push_back({{"name", t.name},
                       {"points", t.surface->points.size()},
                       {"triangles", t.surface->triangles.size()},
                       {"placement", t.placement.rows},
                       {"feature_curves", sharp.curves.size()}});
      else
        std::cout << t.name << " " << t.surface->triangles.size() << " triangles, " << sharp.curves.size()
                  << " sharp curves" << (t.placement.isIdentity() ? "" : ", placed") << "\n";
    }
    if (args.json) std::cout << out.dump() << "\n";
    return 0;
  }
  if (args.what == "features") {
    // Every target's sharp curves at 30 degrees (what feature-pair curve=N names), and
    // the pairings.
    nlohmann::json out = {{"curves", nlohmann::json::array()}, {"pairings", nlohmann::json::array()}};
    for (const kernel::Target& t : state.targets()) {
      const auto sharp = spatial::sharpFeatures(*t.surface, 30);
      const std::vector<kernel::Vec3> points = t.placedPoints();
      for (std::size_t c = 0; c < sharp.curves.size(); ++c) {
        const auto& curve = sharp.curves[c];
        const double length = spatial::curveLength(points, curve);
        kernel::Vec3 centre = kernel::Vec3::Zero();
        for (std::uint32_t p : curve.points) centre += points[p] / double(curve.points.size());
        if (args.json)
          out["curves"].push_back({{"target", t.name},
                                   {"curve", c},
                                   {"closed", curve.closed},
                                   {"points", curve.points.size()},
                                   {"length", length},
                                   {"centre", {centre.x(), centre.y(), centre.z()}}});
        else
          std::cout << t.name << " curve " << c << ": " << (curve.closed ? "closed" : "open") << ", "
                    << curve.points.size() << " points, length " << length << ", centre " << centre.x() << ","
                    << centre.y() << "," << centre.z() << "\n";
      }
    }
    for (const kernel::FeaturePair& f : state.featurePairs()) {
      const std::size_t n = state.size(f.vertexSet());
      if (args.json)
        out["pairings"].push_back({{"feature", f.id}, {"target", f.target}, {"curve", f.curve}, {"vertices", n}});
      else
        std::cout << "feature " << f.id << ": " << n << " vertices on " << f.target << " curve " << f.curve << "\n";
    }
    if (args.json) std::cout << out.dump() << "\n";
    return 0;
  }
  // --group: only its members (of the kind asked for).
  std::vector<std::uint8_t> member;
  if (!args.group.empty()) {
    const kernel::Group* g = state.findGroup(args.group);
    if (!g) throw std::invalid_argument("no group '" + args.group + "' (hexforge list FILE groups lists them)");
    if (std::string(kernel::toString(g->kind)) != args.what)
      throw std::invalid_argument("group '" + args.group + "' holds " + kernel::toString(g->kind) + ", not " + args.what);
    member.assign(g->kind == kernel::GroupKind::Hexes ? m.hexCount() : g->kind == kernel::GroupKind::Faces ? m.hexCount() * 6 : m.vertexCount(), 0);
    for (std::uint32_t e : state.liveMembers(*g, m)) member[e] = 1;
  }
  const auto inGroup = [&](std::uint32_t e) { return member.empty() || member[e] != 0; };
  std::vector<std::string> items;
  if (args.what == "hexes") {
    for (kernel::HexId h = 0; h < m.hexCount(); ++h) {
      if (!m.isLive(h)) continue;
      bool any = false;
      for (int f = 0; f < 6 && !any; ++f) any = selected({h, std::uint8_t(f)});
      if (any && inGroup(h)) items.push_back(std::to_string(h));
    }
  } else if (args.what == "faces") {
    for (kernel::HexId h = 0; h < m.hexCount(); ++h)
      if (m.isLive(h))
        for (int f = 0; f < 6; ++f)
          if (selected({h, std::uint8_t(f)}) && inGroup(kernel::packFace(h, f)))
            items.push_back(std::to_string(h) + ":" + std::to_string(f));
  } else if (args.what == "vertices") {
    std::vector<std::uint8_t> boundary(m.vertexCount(), 0);
    if (args.boundary || args.interface)
      for (const auto& f : m.boundaryFaces())
        if (selected(f))
          for (kernel::VertexId v : m.faceVertices(f)) boundary[v] = 1;
    for (kernel::VertexId v = 0; v < m.vertexCount(); ++v)
      if (m.isVertexLive(v) && ((!args.boundary && !args.interface) || boundary[v]) && inGroup(v))
        items.push_back(std::to_string(v));
  } else {
    throw std::invalid_argument("list what? '" + args.what + "' (use hexes, faces or vertices)");
  }
  if (args.json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& s : items)
      if (args.what == "faces") out.push_back(s);
      else out.push_back(std::stoul(s));
    std::cout << out.dump() << "\n";
  } else {
    for (const auto& s : items) std::cout << s << "\n";
  }
  return 0;
}

}  // namespace hexforge::cli
