#!/usr/bin/python3
# The steam model as an N^3 OpenVDB grid made without a dense N^3 array, for vdb_vs_df3.sh while
# `hfvox voxelize --format vdb` still fills a dense volume first: hfvox voxelizes slabs of the
# box (-8..8, SLAB voxels thick in z) as float DF3 files and pyopenvdb (Debian's python3-openvdb)
# copies each into one grid, zeros left as background. Voxel (i, j, k) is centred where
# `hfvox voxelize --res N --format vdb` puts it. Writes OUT.vdb and OUT's steam.inc.
#
#   steam_vdb_in_slabs.py HFVOX MODEL.hf OUT_DIR N [SLAB]
import os
import subprocess
import sys
import tempfile

import numpy
import pyopenvdb as vdb

LO, HI = -8.0, 8.0


def read_float_df3(path):
    data = open(path, "rb").read()
    start = data.index(b"[Data]\n") + len(b"[Data]\n")
    sizes = {}
    for line in data[:start].decode("ascii").splitlines():
        key = line.split(None, 1)[0].lower() if line.strip() else ""
        if key in ("[x_size]", "[y_size]", "[z_size]"):
            sizes[key] = int(line.split()[1])
    n = (sizes["[x_size]"], sizes["[y_size]"], sizes["[z_size]"])
    return numpy.frombuffer(data, dtype="<f4", offset=start).reshape(n[2], n[1], n[0])


def main():
    if len(sys.argv) not in (5, 6):
        sys.exit("usage: steam_vdb_in_slabs.py HFVOX MODEL.hf OUT_DIR N [SLAB]")
    hfvox, model, out_dir, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    slab = int(sys.argv[5]) if len(sys.argv) == 6 else 25
    size = (HI - LO) / n
    grid = vdb.FloatGrid(0.0)
    with tempfile.TemporaryDirectory() as tmp:
        for z0 in range(0, n, slab):
            nz = min(slab, n - z0)
            box = f"{LO},{LO},{LO + z0 * size!r},{HI},{HI},{LO + (z0 + nz) * size!r}"
            part = os.path.join(tmp, "slab.df3")
            subprocess.run([hfvox, "voxelize", model, "-o", part, "--res", f"{n},{n},{nz}", "--bbox", box,
                            "--format", "df3-float", "--range", "0,0.25", "--quiet"], check=True)
            zyx = read_float_df3(part)
            grid.copyFromArray(numpy.ascontiguousarray(zyx.transpose(2, 1, 0)), ijk=(0, 0, z0), tolerance=0.0)
            print(f"slab z {z0}..{z0 + nz - 1}: {grid.activeVoxelCount()} active voxels", file=sys.stderr)
    # OpenVDB's matrices act on row vectors: the translation is the last row.
    grid.transform = vdb.createLinearTransform([[size, 0, 0, 0], [0, size, 0, 0], [0, 0, size, 0],
                                                [LO + size / 2, LO + size / 2, LO + size / 2, 1]])
    grid.name = "density"
    grid.gridClass = vdb.GridClass.FOG_VOLUME
    os.makedirs(out_dir, exist_ok=True)
    vdb.write(os.path.join(out_dir, "steam.vdb"), grids=[grid])
    with open(os.path.join(out_dir, "steam.inc"), "w") as inc:
        inc.write(f"// steam_vdb_in_slabs.py: {n}x{n}x{n} samples of {model}, voxel-centred; an OpenVDB grid in "
                  "world coordinates: the box steam_Min, steam_Max holds it\n"
                  '#declare steam_File = "steam.vdb";\n#declare steam_Grid = "density";\n'
                  f"#declare steam_Min = <{LO}, {LO}, {LO}>;\n#declare steam_Max = <{HI}, {HI}, {HI}>;\n"
                  f"#declare steam_Resolution = <{n}, {n}, {n}>;\n")


main()
