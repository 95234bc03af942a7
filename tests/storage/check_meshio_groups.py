#!/usr/bin/env python3
"""Reads a mesh file with meshio (the format from its extension: .msh, .inp) and writes what
it found as plain text for storage_tests to compare: points (floats as repr, which
round-trips), cell blocks, cell sets and point sets (names %-quoted). Usage: IN OUT."""
import sys
import urllib.parse

import meshio


def main():
    mesh = meshio.read(sys.argv[1])
    with open(sys.argv[2], "w") as out:
        out.write(f"points {len(mesh.points)}\n")
        for p in mesh.points:
            out.write(" ".join(repr(float(c)) for c in p) + "\n")
        for block in mesh.cells:
            width = block.data.shape[1] if len(block.data) else 0
            out.write(f"cells {block.type} {len(block.data)} {width}\n")
            for cell in block.data:
                out.write(" ".join(str(int(i)) for i in cell) + "\n")
        for name, blocks in mesh.cell_sets.items():
            if name.startswith("gmsh:"):
                continue
            for k, indices in enumerate(blocks):
                if indices is None or len(indices) == 0:
                    continue
                out.write(f"cellset {urllib.parse.quote(name)} {k} {len(indices)}\n")
                out.write(" ".join(str(int(i)) for i in indices) + "\n")
        for name, indices in mesh.point_sets.items():
            out.write(f"pointset {urllib.parse.quote(name)} {len(indices)}\n")
            out.write(" ".join(str(int(i)) for i in indices) + "\n")


if __name__ == "__main__":
    main()
