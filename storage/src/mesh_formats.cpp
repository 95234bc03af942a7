#include "mesh_formats.hpp"

#include "format_medit.hpp"
#include "format_vtk.hpp"

namespace hexforge::storage {

const std::vector<MeshFormat>& meshFormats() {
  static const std::vector<MeshFormat> formats = {
      {.name = "medit", .description = "MEDIT ASCII", .extensions = {".mesh"}, .read = readMeditGrouped,
       .write = writeMeditGrouped},
      {.name = "vtk", .description = "VTK legacy ASCII", .extensions = {".vtk"}, .write = writeVtkLegacyGrouped},
      {.name = "vtu", .description = "VTK XML unstructured grid", .extensions = {".vtu"}, .write = writeVtuGrouped},
  };
  return formats;
}

}  // namespace hexforge::storage
