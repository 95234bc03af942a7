#pragma once
// File-dialog filters made from storage's table of mesh formats, so the dialogs offer
// exactly what Hexforge reads and writes, and an export knows which of two formats that
// share an extension (Gmsh ASCII and binary .msh) the user picked.

#include <QString>

#include <string>

namespace hexforge::gui {

// "Meshes (*.mesh *.msh …);;All files (*)"
QString meshOpenFilter();
// One entry per writable format: "Gmsh 4.1 binary (*.msh);;…"
QString meshSaveFilter();
// The format name of a meshSaveFilter() entry ("msh-binary"); empty for none.
std::string formatOfFilter(const QString& selectedFilter);

}  // namespace hexforge::gui
