#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""Write the mesh fuzz targets' seeds (a triangle, a tetrahedron, a strip) into OUT/<target>/.

The seeds are made here rather than kept as mesh files in the repository: small examples of each
format, so libFuzzer starts from valid input. mesh_header_counts takes a first byte that picks the
format (0 PLY, 1 STL, 2 OFF), then the file. Usage: make_mesh_seeds.py OUT
"""
import struct
import sys
from pathlib import Path

TETRA_POINTS = "0 0 0 1 0 0 0 1 0 0 0 1"

SEEDS = {
    "mesh_header_counts": {
        "tri.ply": b"\x00ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                   b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                   b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        # binary STL: 80-byte header, triangle count, then normal, 3 vertices and attribute bytes
        "tri.stl": b"\x01" + b" " * 80 + struct.pack("<I", 1)
                   + struct.pack("<12f", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0) + b"\x00\x00",
        "tri.off": b"\x02OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
    },
    "mesh_vtk_legacy": {
        "tetra.vtk": f"# vtk DataFile Version 3.0\ntetra\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n{TETRA_POINTS}\n"
                     "POLYGONS 4 16\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n".encode(),
        "strip.vtk": b"# vtk DataFile Version 3.0\nstrip\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
                     b"0 0 0 1 0 0 0 1 0 1 1 0\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\nPOINT_DATA 4\n"
                     b"SCALARS s float 1\nLOOKUP_TABLE default\n0 1 2 3\n",
    },
    "mesh_vtp": {
        "tetra.vtp": f"""<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" NumberOfPolys="4">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">{TETRA_POINTS}</DataArray>
      </Points>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 2 1 0 1 3 0 3 2 1 2 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3 6 9 12</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
""".encode(),
    },
}


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(sys.argv[1])
    for target, files in SEEDS.items():
        (out / target).mkdir(parents=True, exist_ok=True)
        for name, data in files.items():
            (out / target / name).write_bytes(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
