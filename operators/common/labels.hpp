#pragma once
// Wording shared by the operators' labels and messages.

#include <cstddef>
#include <cstdio>
#include <string>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::operators {

// "1 hex", "12 hexes".
inline std::string count(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// A number as labels and messages show it: printf's `format` ("%.6g": 0.1, 1e-06;
// "%.3f": 0.500 for scaled Jacobians).
inline std::string number(double x, const char* format = "%.6g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// "(0.1, 0, 0.5)".
inline std::string vectorText(const kernel::Vec3& v) {
  return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}

// "12:3" — how faces are named in selections, journals and messages.
inline std::string faceName(const kernel::FaceRef& f) { return std::to_string(f.hex) + ":" + std::to_string(int(f.face)); }

}  // namespace hexforge::operators
