#include "hexforge/kernel/mesh.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/huge_pages.hpp"

namespace hexforge::kernel {

namespace {

std::uint32_t cornerHandle(HexId h, int c) { return h * 8u + static_cast<std::uint32_t>(c); }

// Two quads are the same face when they have the same vertex set. `a` is a face of the
// new hex, `b` a face of a candidate that already contains a[0].
bool sameQuad(const std::array<VertexId, 4>& a, const std::array<VertexId, 4>& b) {
  for (VertexId v : a)
    if (v != b[0] && v != b[1] && v != b[2] && v != b[3]) return false;
  return true;
}

std::string quadText(const std::array<VertexId, 4>& q) {
  return "(" + std::to_string(q[0]) + "," + std::to_string(q[1]) + "," + std::to_string(q[2]) + "," +
         std::to_string(q[3]) + ")";
}

}  // namespace

std::array<Vec3, 8> Mesh::cornerPositions(HexId h) const {
  std::array<Vec3, 8> p;
  for (int c = 0; c < 8; ++c) p[c] = positions_[hexVertices_[h][c]];
  return p;
}

std::array<VertexId, 4> Mesh::faceVertices(FaceRef f) const {
  const auto& hv = hexVertices_[f.hex];
  const auto& fc = hex::kFaceCorners[f.face];
  return {hv[fc[0]], hv[fc[1]], hv[fc[2]], hv[fc[3]]};
}

std::vector<FaceRef> Mesh::boundaryFaces() const {
  std::vector<FaceRef> out;
  for (HexId h = 0; h < hexCount(); ++h) {
    if (!hexLive_[h]) continue;
    for (int f = 0; f < 6; ++f)
      if (faceNeighbor_[h][f] == kNone) out.push_back({h, std::uint8_t(f)});
  }
  return out;
}

std::vector<HexId> Mesh::hexesAroundVertex(VertexId v) const {
  std::vector<HexId> out;
  if (!hasVertex(v)) return out;
  forEachCorner(v, [&](HexId h, int) { out.push_back(h); });
  return out;
}

std::vector<HexId> Mesh::hexesAroundVertices(std::span<const VertexId> vertices) const {
  std::vector<HexId> out;
  // A bitmap costs a pass over hexCount()/64 words: worth it once the corners visited
  // (about 8 per vertex) would make sorting dearer than that pass.
  const bool bitmap = vertices.size() * 8 * 64 > hexCount();
  if (!bitmap) {
    for (VertexId v : vertices)
      if (hasVertex(v)) forEachCorner(v, [&](HexId h, int) { out.push_back(h); });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  // Vertices at as many corners as there are hexes: a bitmap of the vertices and one pass
  // over the hexes (in order, no corner lists walked) is cheaper still.
  if (vertices.size() * 8 > hexCount()) {
    std::vector<std::uint64_t> marked((vertexCount() + 63) / 64, 0);
    for (VertexId v : vertices)
      if (hasVertex(v)) marked[v >> 6] |= std::uint64_t(1) << (v & 63);
    std::size_t count = 0;
    for (HexId h = 0; h < hexCount(); ++h) {
      if (!hexLive_[h]) continue;
      for (VertexId v : hexVertices_[h])
        if (marked[v >> 6] >> (v & 63) & 1) {
          ++count;
          break;
        }
    }
    reserveHuge(out, count);
    for (HexId h = 0; h < hexCount(); ++h) {
      if (!hexLive_[h]) continue;
      for (VertexId v : hexVertices_[h])
        if (marked[v >> 6] >> (v & 63) & 1) {
          out.push_back(h);
          break;
        }
    }
    return out;
  }
  std::vector<std::uint64_t> seen((hexCount() + 63) / 64, 0);
  std::size_t count = 0;
  for (VertexId v : vertices) {
    if (!hasVertex(v)) continue;
    forEachCorner(v, [&](HexId h, int) {
      std::uint64_t& word = seen[h >> 6];
      const std::uint64_t bit = std::uint64_t(1) << (h & 63);
      count += (word & bit) == 0;
      word |= bit;
    });
  }
  reserveHuge(out, count);
  for (std::size_t w = 0; w < seen.size(); ++w)
    for (std::uint64_t bits = seen[w]; bits != 0; bits &= bits - 1)
      out.push_back(HexId(w * 64 + std::size_t(std::countr_zero(bits))));
  return out;
}

std::vector<HexId> Mesh::hexesAroundEdge(VertexId a, VertexId b) const {
  std::vector<HexId> out;
  if (!hasVertex(a) || !hasVertex(b)) return out;
  forEachCorner(a, [&](HexId h, int c) {
    for (int n : hex::kCornerFrame[c])
      if (hexVertices_[h][n] == b) out.push_back(h);
  });
  return out;
}

int Mesh::cornerOf(HexId h, VertexId v) const {
  const auto& hv = hexVertices_[h];
  for (int c = 0; c < 8; ++c)
    if (hv[c] == v) return c;
  return -1;
}

bool operator==(const Mesh& a, const Mesh& b) {
  if (a.positions_.size() != b.positions_.size() || a.hexVertices_.size() != b.hexVertices_.size()) return false;
  // Bitwise on coordinates: -0.0 != 0.0 and NaN == NaN, as "bit for bit" demands.
  if (!a.positions_.empty() &&
      std::memcmp(a.positions_.data(), b.positions_.data(), a.positions_.size() * sizeof(Vec3)) != 0)
    return false;
  return a.hexVertices_ == b.hexVertices_ && a.hexLive_ == b.hexLive_;
}

std::uint64_t Mesh::stateHash() const {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  std::uint64_t counts[2] = {positions_.size(), hexVertices_.size()};
  mix(counts, sizeof counts);
  if (!positions_.empty()) mix(positions_.data(), positions_.size() * sizeof(Vec3));
  if (!hexVertices_.empty()) mix(hexVertices_.data(), hexVertices_.size() * sizeof(HexVertices));
  if (!hexLive_.empty()) mix(hexLive_.data(), hexLive_.size());
  return h;
}

std::size_t Mesh::memoryBytes() const {
  return positions_.capacity() * sizeof(Vec3) + starHead_.capacity() * sizeof(std::uint32_t) +
         hexVertices_.capacity() * sizeof(HexVertices) + cornerNext_.capacity() * sizeof(cornerNext_[0]) +
         faceNeighbor_.capacity() * sizeof(faceNeighbor_[0]) + hexLive_.capacity();
}

void Mesh::reserve(std::size_t vertices, std::size_t hexes) {
  reserveHuge(positions_, vertices);
  reserveHuge(starHead_, vertices);
  reserveHuge(hexVertices_, hexes);
  reserveHuge(cornerNext_, hexes);
  reserveHuge(faceNeighbor_, hexes);
  reserveHuge(hexLive_, hexes);
}

// ---- primitive steps ---------------------------------------------------------------

VertexId Mesh::pushVertex(Vec3 p) {
  if (positions_.size() >= kMaxVertices) throw KernelError("mesh vertex id space exhausted");
  positions_.push_back(p);
  starHead_.push_back(kNone);
  return VertexId(positions_.size() - 1);
}

void Mesh::popVertex() {
  positions_.pop_back();
  starHead_.pop_back();
}

HexId Mesh::pushHex(HexVertices verts, bool live) {
  if (hexVertices_.size() >= kMaxHexes) throw KernelError("mesh hex id space exhausted");
  for (VertexId v : verts)
    if (v >= positions_.size())
      throw InvariantViolation("new hex uses vertex " + std::to_string(v) + ", which does not exist");
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (verts[i] == verts[j])
        throw InvariantViolation("new hex repeats vertex " + std::to_string(verts[i]) + " (corners " +
                                 std::to_string(i) + " and " + std::to_string(j) + ")");
  const HexId h = HexId(hexVertices_.size());
  hexVertices_.push_back(verts);
  cornerNext_.push_back({kNone, kNone, kNone, kNone, kNone, kNone, kNone, kNone});
  faceNeighbor_.push_back({kNone, kNone, kNone, kNone, kNone, kNone});
  hexLive_.push_back(0);
  if (live) {
    try {
      link(h);
    } catch (...) {
      popHex();
      throw;
    }
  }
  return h;
}

void Mesh::popHex() {
  const HexId h = HexId(hexVertices_.size() - 1);
  if (hexLive_[h]) unlink(h);
  hexVertices_.pop_back();
  cornerNext_.pop_back();
  faceNeighbor_.pop_back();
  hexLive_.pop_back();
}

void Mesh::killHex(HexId h) { unlink(h); }
void Mesh::reviveHex(HexId h) { link(h); }

void Mesh::insertCorner(VertexId v, std::uint32_t ch) {
  if (starHead_[v] == kNone) ++usedVertices_;
  std::uint32_t* slot = &starHead_[v];
  while (*slot != kNone && *slot < ch) slot = &cornerNext_[*slot >> 3][*slot & 7];
  cornerNext_[ch >> 3][ch & 7] = *slot;
  *slot = ch;
}

void Mesh::eraseCorner(VertexId v, std::uint32_t ch) {
  std::uint32_t* slot = &starHead_[v];
  while (*slot != ch) slot = &cornerNext_[*slot >> 3][*slot & 7];
  *slot = cornerNext_[ch >> 3][ch & 7];
  cornerNext_[ch >> 3][ch & 7] = kNone;
  if (starHead_[v] == kNone) --usedVertices_;
}

FaceHandle Mesh::findPartner(HexId h, int f, bool* overfull) const {
  const auto quad = faceVertices({h, std::uint8_t(f)});
  FaceHandle partner = kNone;
  for (std::uint32_t c = starHead_[quad[0]]; c != kNone; c = cornerNext_[c >> 3][c & 7]) {
    const HexId other = c >> 3;
    if (other == h) continue;
    const auto& ov = hexVertices_[other];
    for (int g : hex::kCornerFaces[c & 7]) {
      // Cheap reject first: a partner face has quad[0] at this corner, so the corner
      // diagonally across must hold quad[2] (most candidates fail here).
      const auto& fc = hex::kFaceCorners[g];
      int k = 0;
      while (fc[k] != int(c & 7)) ++k;
      if (ov[fc[(k + 2) & 3]] != quad[2]) continue;
      if (!sameQuad(quad, faceVertices({other, std::uint8_t(g)}))) continue;
      if (faceNeighbor_[other][g] != kNone || partner != kNone) {
        if (overfull) {
          *overfull = true;
          return kNone;
        }
        throw InvariantViolation("face " + quadText(quad) + " would be shared by more than two hexes (hex " +
                                 std::to_string(h) + " and hex " + std::to_string(other) + " among them)");
      }
      partner = packFace(other, g);
    }
  }
  return partner;
}

void Mesh::link(HexId h) {
  // Find all partners before writing anything, so a conflict leaves the mesh untouched.
  std::array<FaceHandle, 6> partners;
  for (int f = 0; f < 6; ++f) partners[f] = findPartner(h, f, nullptr);
  for (int f = 0; f < 6; ++f) {
    faceNeighbor_[h][f] = partners[f];
    if (partners[f] != kNone) faceNeighbor_[partners[f] / 6][partners[f] % 6] = packFace(h, f);
  }
  for (int c = 0; c < 8; ++c) insertCorner(hexVertices_[h][c], cornerHandle(h, c));
  hexLive_[h] = 1;
  ++liveHexes_;
}

void Mesh::unlink(HexId h) {
  for (int f = 0; f < 6; ++f) {
    const FaceHandle p = faceNeighbor_[h][f];
    if (p != kNone) faceNeighbor_[p / 6][p % 6] = kNone;
    faceNeighbor_[h][f] = kNone;
  }
  for (int c = 0; c < 8; ++c) eraseCorner(hexVertices_[h][c], cornerHandle(h, c));
  hexLive_[h] = 0;
  --liveHexes_;
}

// ---- bulk build --------------------------------------------------------------------

Mesh Mesh::fromSoup(HexSoup soup, BuildPolicy policy, BuildReport* report) {
  return build(std::move(soup), nullptr, policy, report);
}

Mesh Mesh::fromState(HexSoup allHexes, const std::vector<std::uint8_t>& live) {
  if (live.size() != allHexes.hexes.size())
    throw InvariantViolation("state has " + std::to_string(allHexes.hexes.size()) + " hexes but " +
                             std::to_string(live.size()) + " liveness flags");
  return build(std::move(allHexes), &live, BuildPolicy::Strict, nullptr);
}

Mesh Mesh::build(HexSoup soup, const std::vector<std::uint8_t>* live, BuildPolicy policy, BuildReport* report) {
  Mesh m;
  if (soup.hexes.size() > kMaxHexes) throw KernelError("too many hexes for 32-bit corner handles");
  const std::size_t nv = soup.points.size(), nh = soup.hexes.size();
  for (std::size_t h = 0; h < nh; ++h) {
    const auto& hv = soup.hexes[h];
    for (int i = 0; i < 8; ++i) {
      if (hv[i] >= nv)
        throw InvariantViolation("hex " + std::to_string(h) + " uses vertex " + std::to_string(hv[i]) +
                                 ", which does not exist");
      for (int j = i + 1; j < 8; ++j)
        if (hv[i] == hv[j])
          throw InvariantViolation("hex " + std::to_string(h) + " repeats vertex " + std::to_string(hv[i]));
    }
  }
  m.positions_ = std::move(soup.points);
  m.hexVertices_ = std::move(soup.hexes);
  // Huge pages first: on these VMs touching fresh 4 KiB pages dominates a bulk build.
  reserveHuge(m.starHead_, nv);
  reserveHuge(m.cornerNext_, nh);
  reserveHuge(m.faceNeighbor_, nh);
  m.starHead_.assign(nv, kNone);
  m.cornerNext_.resize(nh);
  m.faceNeighbor_.assign(nh, {kNone, kNone, kNone, kNone, kNone, kNone});
  if (live) {
    m.hexLive_.resize(nh);
    for (std::size_t h = 0; h < nh; ++h) m.hexLive_[h] = (*live)[h] ? 1 : 0;
  } else {
    m.hexLive_.assign(nh, 1);
  }
  m.liveHexes_ = std::size_t(std::count(m.hexLive_.begin(), m.hexLive_.end(), std::uint8_t(1)));

  // Vertex stars as one contiguous array (counting sort by vertex, ascending corner
  // handles within each star): face matching then reads each star from one cache-friendly
  // run instead of chasing list links across the whole mesh.
  std::vector<std::uint32_t> starBegin;
  reserveHuge(starBegin, nv + 1);
  starBegin.assign(nv + 1, 0);
  for (std::size_t h = 0; h < nh; ++h)
    if (m.hexLive_[h])
      for (VertexId v : m.hexVertices_[h]) ++starBegin[v + 1];
  for (std::size_t v = 0; v < nv; ++v) starBegin[v + 1] += starBegin[v];
  std::vector<std::uint32_t> stars;
  reserveHuge(stars, std::size_t(nh) * 8);
  stars.resize(std::size_t(m.liveHexes_) * 8);
  {
    std::vector<std::uint32_t> fill(starBegin.begin(), starBegin.end() - 1);
    for (std::size_t h = 0; h < nh; ++h)
      if (m.hexLive_[h])
        for (int c = 0; c < 8; ++c) stars[fill[m.hexVertices_[h][c]]++] = cornerHandle(HexId(h), c);
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const std::uint32_t b = starBegin[v], e = starBegin[v + 1];
    if (b == e) continue;
    ++m.usedVertices_;
    m.starHead_[v] = stars[b];
    for (std::uint32_t i = b; i < e; ++i) {
      const std::uint32_t ch = stars[i];
      m.cornerNext_[ch >> 3][ch & 7] = i + 1 < e ? stars[i + 1] : kNone;
    }
  }

  // Each quad is matched at its smallest vertex: every face anchored at v looks for its
  // partner among the other corners of v's star.
  struct Anchored {
    FaceHandle face;
    std::array<VertexId, 3> others;  // the face's other vertices, ascending
  };
  std::vector<Anchored> anchored;
  for (std::size_t v = 0; v < nv; ++v) {
    anchored.clear();
    for (std::uint32_t i = starBegin[v]; i < starBegin[v + 1]; ++i) {
      const HexId h = stars[i] >> 3;
      const int c = int(stars[i] & 7);
      const auto& hv = m.hexVertices_[h];
      for (int f : hex::kCornerFaces[c]) {
        const int slot = hex::cornerSlotInFace(f, c);
        const auto& fc = hex::kFaceCorners[f];
        const VertexId a = hv[fc[(slot + 1) & 3]], d = hv[fc[(slot + 2) & 3]], b = hv[fc[(slot + 3) & 3]];
        if (a < v || d < v || b < v) continue;
        std::array<VertexId, 3> others{a, d, b};
        std::sort(others.begin(), others.end());
        anchored.push_back({packFace(h, f), others});
      }
    }
    // Sorted by the other three vertices, the faces of one quad are adjacent: a run of
    // two is a pair, longer runs are overfull. (Comparing every pair instead is quadratic
    // in the star: 16K copies of one hex took seconds.)
    std::sort(anchored.begin(), anchored.end(), [](const Anchored& x, const Anchored& y) {
      return x.others != y.others ? x.others < y.others : x.face < y.face;
    });
    for (std::size_t i = 0; i < anchored.size();) {
      std::size_t j = i + 1;
      while (j < anchored.size() && anchored[j].others == anchored[i].others) ++j;
      const std::size_t sharers = j - i;
      if (sharers == 2) {
        m.faceNeighbor_[anchored[i].face / 6][anchored[i].face % 6] = anchored[i + 1].face;
        m.faceNeighbor_[anchored[i + 1].face / 6][anchored[i + 1].face % 6] = anchored[i].face;
      } else if (sharers > 2) {
        if (policy == BuildPolicy::Strict) {
          const FaceRef f = unpackFace(anchored[i].face);
          throw InvariantViolation("face " + quadText(m.faceVertices(f)) + " of hex " + std::to_string(f.hex) +
                                   " is shared by " + std::to_string(sharers) + " hexes");
        }
        if (report)
          for (std::size_t k = i; k < j; ++k) report->overfullFaces.push_back(unpackFace(anchored[k].face));
      }
      i = j;
    }
  }
  std::size_t overfullQuads = 0;
  if (report) {
    // Every face of an overfull quad stays unpaired; count the distinct quads.
    std::vector<std::array<VertexId, 4>> quads;
    for (FaceRef f : report->overfullFaces) {
      auto q = m.faceVertices(f);
      std::sort(q.begin(), q.end());
      quads.push_back(q);
    }
    std::sort(quads.begin(), quads.end());
    overfullQuads = std::unique(quads.begin(), quads.end()) - quads.begin();
    report->overfullQuads = overfullQuads;
  }
  return m;
}

}  // namespace hexforge::kernel
