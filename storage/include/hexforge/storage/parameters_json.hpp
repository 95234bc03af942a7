#pragma once
// Reading back the canonical JSON the kernel writes for event parameters and selections
// (kernel::toJson, parameters.hpp), for project files and journals.
//
// Parameters: one JSON object of scalars. true/false → bool; a number spelled as an
// integer → int64; a number with '.', 'e' or 'E' → double (the kernel writes integral
// doubles as "2.0"); a string → string.
// Selection: an object with any of "hexes": [id...], "faces": [[hex, face]...],
// "edges": [[a, b]...], "vertices": [id...]; `{}` is the empty selection.
// Anything else — another type, an unknown selection key, a face index above 5, a
// negative id, an id that is not a 32-bit element id (≥ 4294967295), an integer outside
// int64, a duplicate key — throws JsonError naming the key and the problem.

#include <stdexcept>
#include <string_view>

#include "hexforge/kernel/parameters.hpp"

namespace hexforge::storage {

class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

kernel::Parameters parametersFromJson(std::string_view json);
kernel::Selection selectionFromJson(std::string_view json);

}  // namespace hexforge::storage
