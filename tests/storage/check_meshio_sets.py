#!/usr/bin/env python3
"""Reads a mesh file with meshio (and, for Exodus, its side sets and block names with
netCDF4, which meshio does not read) and writes what it found as plain text for
storage_tests: floats as repr (round-trips), names %-quoted. Usage: IN OUT."""
import sys
from urllib.parse import quote

import meshio


def name(s):
    return quote(s, safe="")


def main():
    path, out_path = sys.argv[1], sys.argv[2]
    mesh = meshio.read(path)
    with open(out_path, "w") as out:
        out.write(f"points {len(mesh.points)}\n")
        for p in mesh.points:
            out.write(" ".join(repr(float(c)) for c in p) + "\n")
        for block in mesh.cells:
            out.write(f"cells {block.type} {len(block.data)}\n")
            for cell in block.data:
                out.write(" ".join(str(int(i)) for i in cell) + "\n")
        for key, arrays in mesh.cell_data.items():
            values = [float(v) for array in arrays for v in array.ravel()]
            out.write(f"celldata {name(key)} {len(values)}\n")
            out.write("".join(repr(v) + "\n" for v in values))
        for key, array in mesh.point_data.items():
            values = [float(v) for v in array.ravel()]
            out.write(f"pointdata {name(key)} {len(values)}\n")
            out.write("".join(repr(v) + "\n" for v in values))
        for key, indices in mesh.point_sets.items():
            out.write(f"pointset {name(key)} {len(indices)}\n")
            out.write("".join(f"{int(i)}\n" for i in indices))
        if path.endswith((".exo", ".e", ".ex2")):
            import netCDF4

            with netCDF4.Dataset(path) as nc:
                def names(var):
                    if var not in nc.variables:
                        return []
                    v = nc.variables[var]
                    v.set_auto_mask(False)
                    return [b"".join(c).decode("UTF-8").rstrip("\0") for c in v[:]]

                for n in names("eb_names"):
                    out.write(f"block {name(n)}\n")
                for i, n in enumerate(names("ss_names"), start=1):
                    elems = nc.variables.get(f"elem_ss{i}")
                    sides = nc.variables.get(f"side_ss{i}")
                    pairs = list(zip(elems[:], sides[:])) if elems is not None else []
                    out.write(f"sideset {name(n)} {len(pairs)}\n")
                    out.write("".join(f"{int(e)} {int(s)}\n" for e, s in pairs))


if __name__ == "__main__":
    main()
