#include "mesh_formats.hpp"

#include "format_medit.hpp"
#include "format_vtk.hpp"
#include "hexforge/storage/abaqus.hpp"
#include "hexforge/storage/exodus.hpp"
#include "hexforge/storage/gmsh.hpp"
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
      // Reading takes any .msh (2.2 or 4.1, ASCII or binary); the encoding only matters
      // when writing, where the extension picks ASCII and --format msh-binary binary.
      {.name = "msh", .description = "Gmsh 4.1 ASCII", .extensions = {".msh"}, .read = readGmsh,
       .write = writeGmshAscii},
      {.name = "msh-binary", .description = "Gmsh 4.1 binary", .extensions = {".msh"}, .read = readGmsh,
       .write = writeGmshBinary},
      {.name = "inp", .description = "Abaqus input, C3D8 elements", .extensions = {".inp"}, .read = readAbaqus,
       .write = writeAbaqus},
      {.name = "exodus", .description = "Exodus II", .extensions = {".exo", ".e", ".ex2"}, .read = readExodus,
       .write = writeExodus},
      {.name = "ovm", .description = "OpenVolumeMesh ASCII", .extensions = {".ovm"}, .read = readOvm, .write = writeOvm},
  };
  return formats;
}

}  // namespace hexforge::storage
