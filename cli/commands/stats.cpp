#include <iostream>

#include "commands/commands.hpp"
#include "hexforge/kernel/statistics.hpp"
#include "hexforge/storage/mesh_files.hpp"
#include "statistics_report.hpp"

namespace hexforge::cli {

int runStats(const StatsArgs& args) {
  // Lenient: stats is the tool people run on a broken mesh to learn what is wrong.
  auto loaded = storage::loadMesh(args.file, kernel::BuildPolicy::Lenient);
  const auto stats = kernel::computeStatistics(loaded.mesh, &loaded.report);
  if (args.json) {
    auto json = statisticsJson(stats);
    json["file"] = args.file.string();
    json["notes"] = loaded.notes;
    json["groups"] = nlohmann::json::array();
    for (const auto& g : loaded.groups)
      json["groups"].push_back({{"name", g.name}, {"kind", storage::toString(g.kind)}, {"members", g.members.size()}});
    std::cout << json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    std::cout << args.file.string() << "\n" << statisticsTable(stats);
    for (const auto& g : loaded.groups)
      std::cout << "  group " << g.name << ": " << g.members.size() << " " << storage::toString(g.kind) << "\n";
    for (const auto& note : loaded.notes) std::cout << "  note: " << note << "\n";
  }
  return 0;
}

}  // namespace hexforge::cli
