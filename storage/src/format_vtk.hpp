#pragma once
// VTK legacy `.vtk` and XML `.vtu` as rows of the format table (mesh_formats.hpp). Cells
// carry the scaled Jacobian as cell data, groups as arrays (vtk.hpp).

#include <filesystem>

#include "hexforge/storage/grouped_soup.hpp"

namespace hexforge::storage {

GroupedSoup readVtkLegacyGrouped(const std::filesystem::path& path);
GroupedSoup readVtuGrouped(const std::filesystem::path& path);
void writeVtkLegacyGrouped(const std::filesystem::path& path, const GroupedSoup& mesh);
void writeVtuGrouped(const std::filesystem::path& path, const GroupedSoup& mesh);

}  // namespace hexforge::storage
