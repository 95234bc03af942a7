#pragma once
// MEDIT `.mesh` as a row of the format table (mesh_formats.hpp).

#include <filesystem>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

GroupedSoup readMeditGrouped(const std::filesystem::path& path);
void writeMeditGrouped(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
