#pragma once
// `name=value` words → typed parameters and a selection, guided by an operator's
// declaration. One parser for `hexforge apply`, the journal language (journal.hpp) and
// the GUI.
//
//   hexes=1,2,3   faces=12:3,13:3   edges=4-5,6-7   vertices=8,9   distance=0.5   axis=z
//   by=0.1,0,0   (a Vec3 parameter: three numbers)

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexforge/kernel/operator.hpp"

namespace hexforge::kernel {

struct OperatorArguments {
  Parameters parameters;
  Selection selection;
};

// A word that does not parse; `word` is its index in the list (journals turn it into a
// column).
class ArgumentError : public std::invalid_argument {
 public:
  ArgumentError(std::size_t word, const std::string& message) : std::invalid_argument(message), word(word) {}
  std::size_t word;
};

// Throws ArgumentError naming the word and what was expected. Types only: ranges are
// completeParameters' business.
OperatorArguments parseOperatorArguments(const OperatorDeclaration& declaration,
                                         const std::vector<std::string>& words);

// The inverse: the selection (hexes, faces, edges, vertices), then `name=value` words for
// parameters that differ from their defaults in declaration order, e.g.
// {"faces=12:3,13:3", "distance=0.5"}. Reals print as
// the shortest text that reads back to the same bits; strings are returned raw (a
// journal quotes them where needed).
// One value as the text after `name=`: 0.5, true, 0.1,0.0,0.0; a string raw.
std::string formatParameterValue(const ParamValue& value);

std::vector<std::string> formatOperatorArguments(const OperatorDeclaration& declaration,
                                                 const Parameters& parameters,
                                                 const Selection& selection);

}  // namespace hexforge::kernel
