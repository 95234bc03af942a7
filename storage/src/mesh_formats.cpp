#include "mesh_formats.hpp"

#include "format_medit.hpp"
#include "format_vtk.hpp"
#include "hexforge/storage/exodus.hpp"
#include "hexforge/storage/ovm.hpp"

namespace hexforge::storage {

const std::vector<MeshFormat>& meshFormats() {
  static const std::vector<MeshFormat> formats = {
      {.name = "medit", .description = "MEDIT ASCII", .extensions = {".mesh"}, .read = readMeditGrouped,
       .write = writeMeditGrouped},
      {.name = "vtk", .description = "VTK legacy ASCII", .extensions = {".vtk"}, .read = readVtkLegacyGrouped,
       .write = writeVtkLegacyGrouped},
      {.name = "vtu", .description = "VTK XML unstructured grid", .extensions = {".vtu"}, .read = readVtuGrouped,
       .write = writeVtuGrouped},
      {.name = "exodus", .description = "Exodus II", .extensions = {".exo", ".e", ".ex2"}, .read = readExodus,
       .write = writeExodus},
      {.name = "ovm", .description = "OpenVolumeMesh ASCII", .extensions = {".ovm"}, .read = readOvm, .write = writeOvm},
  };
  return formats;
}

}  // namespace hexforge::storage
