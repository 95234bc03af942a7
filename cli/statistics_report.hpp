#pragma once
// How `hexforge stats` presents MeshStatistics: a readable table or one JSON object.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hexforge/kernel/statistics.hpp"

namespace hexforge::cli {

nlohmann::json statisticsJson(const kernel::MeshStatistics& s);
std::string statisticsTable(const kernel::MeshStatistics& s);

}  // namespace hexforge::cli
