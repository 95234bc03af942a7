#pragma once
// Operator help generated from declarations, for `hexforge ops` and `hexforge help OP`.

#include <string>

#include "hexforge/kernel/operator.hpp"

namespace hexforge::cli {

std::string operatorSummaryLine(const kernel::OperatorDeclaration& d);
std::string operatorHelp(const kernel::OperatorDeclaration& d, const std::string& plugin);

}  // namespace hexforge::cli
