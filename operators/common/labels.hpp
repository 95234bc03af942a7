#pragma once
// Wording shared by the operators' labels and messages.

#include <cstddef>
#include <string>

#include "hexforge/kernel/ids.hpp"

namespace hexforge::operators {

// "1 hex", "12 hexes".
inline std::string count(std::size_t n, const char* singular, const char* plural) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural);
}

// "12:3" — how faces are named in selections, journals and messages.
inline std::string faceName(const kernel::FaceRef& f) { return std::to_string(f.hex) + ":" + std::to_string(int(f.face)); }

}  // namespace hexforge::operators
