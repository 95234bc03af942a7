#pragma once
// `name=value` words → typed parameters and a selection, guided by an operator's
// declaration. Shared by `hexforge apply` and the journal language.
//
//   hexes=1,2,3   faces=12:3,13:3   edges=4-5,6-7   vertices=8,9   distance=0.5   axis=z

#include <string>
#include <vector>

#include "hexforge/kernel/operator.hpp"

namespace hexforge::cli {

struct OperatorArguments {
  kernel::Parameters parameters;
  kernel::Selection selection;
};

// Throws std::invalid_argument naming the word and what was expected.
OperatorArguments parseOperatorArguments(const kernel::OperatorDeclaration& declaration,
                                         const std::vector<std::string>& words);

// The inverse: `name=value` words for parameters that differ from their defaults, then
// the selection (stable order), e.g. {"distance=0.5", "faces=12:3,13:3"}.
std::vector<std::string> formatOperatorArguments(const kernel::OperatorDeclaration& declaration,
                                                 const kernel::Parameters& parameters,
                                                 const kernel::Selection& selection);

}  // namespace hexforge::cli
