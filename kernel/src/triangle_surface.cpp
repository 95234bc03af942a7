#include "hexforge/kernel/triangle_surface.hpp"

#include <bit>
#include <cmath>
#include <cstring>

#include "hexforge/kernel/errors.hpp"

namespace hexforge::kernel {

namespace {

constexpr std::uint8_t kFormat = 1;
constexpr std::size_t kHeader = 1 + 4 + 4;

static_assert(std::endian::native == std::endian::little, "the blob encodings are written for little-endian hosts");

void putU32(std::string& out, std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); }
std::uint32_t getU32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

}  // namespace

std::string encodeTriangleSurface(const TriangleSurface& s) {
  std::string out;
  out.reserve(kHeader + s.points.size() * 24 + s.triangles.size() * 12);
  out.push_back(char(kFormat));
  putU32(out, std::uint32_t(s.points.size()));
  putU32(out, std::uint32_t(s.triangles.size()));
  for (const Vec3& p : s.points) out.append(reinterpret_cast<const char*>(p.data()), 24);
  for (const auto& t : s.triangles) out.append(reinterpret_cast<const char*>(t.data()), 12);
  return out;
}

TriangleSurface decodeTriangleSurface(std::string_view bytes) {
  auto fail = [](const std::string& problem) -> TriangleSurface {
    throw KernelError("triangle surface blob: " + problem);
  };
  if (bytes.size() < kHeader) return fail("only " + std::to_string(bytes.size()) + " bytes");
  if (std::uint8_t(bytes[0]) != kFormat) return fail("unknown format " + std::to_string(std::uint8_t(bytes[0])));
  const std::uint64_t points = getU32(bytes.data() + 1), triangles = getU32(bytes.data() + 5);
  const std::uint64_t expected = kHeader + points * 24 + triangles * 12;
  if (bytes.size() != expected)
    return fail(std::to_string(points) + " points and " + std::to_string(triangles) + " triangles take " +
                std::to_string(expected) + " bytes, the blob has " + std::to_string(bytes.size()));
  TriangleSurface s;
  s.points.resize(points);
  s.triangles.resize(triangles);
  const char* p = bytes.data() + kHeader;
  for (std::size_t i = 0; i < points; ++i, p += 24) {
    std::memcpy(s.points[i].data(), p, 24);
    if (!s.points[i].allFinite()) return fail("point " + std::to_string(i) + " is not finite");
  }
  for (std::size_t i = 0; i < triangles; ++i, p += 12) {
    std::memcpy(s.triangles[i].data(), p, 12);
    for (std::uint32_t c : s.triangles[i])
      if (c >= points)
        return fail("triangle " + std::to_string(i) + " names point " + std::to_string(c) + " of " +
                    std::to_string(points));
  }
  return s;
}

}  // namespace hexforge::kernel
