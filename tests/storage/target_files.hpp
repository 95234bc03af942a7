#pragma once
// Writers for the target surface tests: one small surface in every format the reader
// takes, with coordinates that are exact in float and in decimal, so each format must give
// the same triangles bit for bit.

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::storage::test {

struct PolygonSurface {
  std::vector<kernel::Vec3> points;
  std::vector<std::vector<std::uint32_t>> faces;  // polygons, counter-clockwise from outside
};

// The box [0, 2] × [0, 1] × [0, 0.5]: 8 points, 6 quads, closed.
inline PolygonSurface box() {
  return {.points = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 0.5}, {2, 0, 0.5}, {2, 1, 0.5}, {0, 1, 0.5}},
          .faces = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
}

// The fan the reader makes of a polygon.
inline std::vector<std::array<std::uint32_t, 3>> fan(const PolygonSurface& s) {
  std::vector<std::array<std::uint32_t, 3>> out;
  for (const auto& f : s.faces)
    for (std::size_t k = 1; k + 1 < f.size(); ++k) out.push_back({f[0], f[k], f[k + 1]});
  return out;
}

inline std::string toObj(const PolygonSurface& s) {
  std::ostringstream out;
  out << "# box\no box\n";
  for (const auto& p : s.points) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : s.faces) {
    out << 'f';
    for (auto v : f) out << ' ' << v + 1;
    out << '\n';
  }
  return out.str();
}

inline std::string toOff(const PolygonSurface& s) {
  std::ostringstream out;
  out << "OFF\n" << s.points.size() << ' ' << s.faces.size() << " 0\n";
  for (const auto& p : s.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : s.faces) {
    out << f.size();
    for (auto v : f) out << ' ' << v;
    out << '\n';
  }
  return out.str();
}

inline std::string plyHeader(const PolygonSurface& s, const char* format) {
  std::ostringstream out;
  out << "ply\nformat " << format << " 1.0\ncomment box\nelement vertex " << s.points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << s.faces.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  return out.str();
}

inline std::string toAsciiPly(const PolygonSurface& s) {
  std::ostringstream out;
  out << plyHeader(s, "ascii");
  for (const auto& p : s.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const auto& f : s.faces) {
    out << f.size();
    for (auto v : f) out << ' ' << v;
    out << '\n';
  }
  return out.str();
}

template <class T>
void appendLittleEndian(std::string& out, T value) {
  static_assert(std::endian::native == std::endian::little);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

inline std::string toBinaryPly(const PolygonSurface& s) {
  std::string out = plyHeader(s, "binary_little_endian");
  for (const auto& p : s.points)
    for (int c = 0; c < 3; ++c) appendLittleEndian(out, float(p[c]));
  for (const auto& f : s.faces) {
    appendLittleEndian(out, std::uint8_t(f.size()));
    for (auto v : f) appendLittleEndian(out, std::int32_t(v));
  }
  return out;
}

inline std::string toAsciiStl(const PolygonSurface& s) {
  std::ostringstream out;
  out << "solid box\n";
  for (const auto& t : fan(s)) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (auto v : t) out << "      vertex " << s.points[v].x() << ' ' << s.points[v].y() << ' ' << s.points[v].z() << '\n';
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid box\n";
  return out.str();
}

inline std::string toBinaryStl(const PolygonSurface& s) {
  std::string out(80, ' ');
  const auto triangles = fan(s);
  appendLittleEndian(out, std::uint32_t(triangles.size()));
  for (const auto& t : triangles) {
    for (int c = 0; c < 3; ++c) appendLittleEndian(out, 0.0f);
    for (auto v : t)
      for (int c = 0; c < 3; ++c) appendLittleEndian(out, float(s.points[v][c]));
    out.append(2, '\0');
  }
  return out;
}

}  // namespace hexforge::storage::test
