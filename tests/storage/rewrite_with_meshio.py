#!/usr/bin/env python3
"""Reads a mesh with meshio and writes it again with meshio's own writer, so storage_tests can
check Hexforge reads what meshio writes. Usage: IN OUT [ascii|binary|zlib|legacy42|legacy51];
zlib is meshio's default writer for OUT's extension (for .vtu: binary, zlib)."""
import sys

import meshio


def main():
    mesh = meshio.read(sys.argv[1])
    out, how = sys.argv[2], sys.argv[3]
    if how == "ascii":
        meshio.write(out, mesh, binary=False)
    elif how == "binary":
        meshio.write(out, mesh, binary=True, compression=None)
    elif how == "zlib":
        meshio.write(out, mesh)
    elif how.startswith("legacy"):
        # meshio's legacy writer refuses blanks in array names (VTK's %20 is not its way).
        mesh.point_data = {k.replace(" ", "_"): v for k, v in mesh.point_data.items()}
        mesh.cell_data = {k.replace(" ", "_"): v for k, v in mesh.cell_data.items()}
        if how == "legacy42":
            meshio.vtk.write(out, mesh, fmt_version="4.2", binary=False)
        else:
            meshio.vtk.write(out, mesh, binary=False)
    else:
        raise SystemExit(f"unknown mode {how}")


if __name__ == "__main__":
    main()
