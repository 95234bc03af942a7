#!/usr/bin/env python3
"""Reads a VTK file with meshio and writes what it found as plain text (floats as repr, which
round-trips), so storage_tests can compare it with what was written. Usage: IN OUT."""
import sys

import meshio


def main():
    mesh = meshio.read(sys.argv[1])
    with open(sys.argv[2], "w") as out:
        out.write(f"points {len(mesh.points)}\n")
        for p in mesh.points:
            out.write(" ".join(repr(float(c)) for c in p) + "\n")
        for block in mesh.cells:
            out.write(f"cells {block.type} {len(block.data)}\n")
            for cell in block.data:
                out.write(" ".join(str(int(i)) for i in cell) + "\n")
        for name, arrays in mesh.cell_data.items():
            values = [float(v) for array in arrays for v in array.ravel()]
            out.write(f"celldata {name} {len(values)}\n")
            for v in values:
                out.write(repr(v) + "\n")


if __name__ == "__main__":
    main()
