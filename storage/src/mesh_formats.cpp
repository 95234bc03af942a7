#include "mesh_formats.hpp"

#include "format_medit.hpp"
#include "format_vtk.hpp"
#include "hexforge/storage/abaqus.hpp"
#include "hexforge/storage/gmsh.hpp"

namespace hexforge::storage {

const std::vector<MeshFormat>& meshFormats() {
  static const std::vector<MeshFormat> formats = {
      {.name = "medit", .description = "MEDIT ASCII", .extensions = {".mesh"}, .read = readMeditGrouped,
       .write = writeMeditGrouped},
      {.name = "vtk", .description = "VTK legacy ASCII", .extensions = {".vtk"}, .write = writeVtkLegacyGrouped},
      {.name = "vtu", .description = "VTK XML unstructured grid", .extensions = {".vtu"}, .write = writeVtuGrouped},
      // Reading takes any .msh (2.2 or 4.1, ASCII or binary); the encoding only matters
      // when writing, where the extension picks ASCII and --format msh-binary binary.
      {.name = "msh", .description = "Gmsh 4.1 ASCII", .extensions = {".msh"}, .read = readGmsh,
       .write = writeGmshAscii},
      {.name = "msh-binary", .description = "Gmsh 4.1 binary", .extensions = {".msh"}, .read = readGmsh,
       .write = writeGmshBinary},
      {.name = "inp", .description = "Abaqus input, C3D8 elements", .extensions = {".inp"}, .read = readAbaqus,
       .write = writeAbaqus},
  };
  return formats;
}

}  // namespace hexforge::storage
