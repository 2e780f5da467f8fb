#!/usr/bin/python3
# A float DF3 (the extended format, Binary, Little endian) written as an OpenVDB float grid by
# pyopenvdb (Debian's python3-openvdb), an OpenVDB writer independent of ours: voxel (i, j, k)
# holds sample (i, j, k) and its centre sits where the DF3 puts that sample in BOX,
# lo + (i + 1/2) (hi - lo) / n.
#
#   df3_to_vdb.py IN.df3 OUT.vdb x0,y0,z0,x1,y1,z1 [GRID]
import sys

import numpy
import pyopenvdb as vdb


def read_float_df3(path):
    data = open(path, "rb").read()
    header = {}
    pos = 0
    while True:
        end = data.index(b"\n", pos)
        line = data[pos:end].decode("ascii").split("//")[0].strip()
        pos = end + 1
        if line.lower() == "[data]":
            break
        key, value = line.split(None, 1)
        header[key.lower()] = value.strip().lower()
    if header.get("[type]") != "float" or header.get("[format]") != "binary" or header.get("[endian]", "little") != "little":
        sys.exit(f"df3_to_vdb: {path}: only Binary Little-endian Float DF3 files")
    n = [int(header[k]) for k in ("[x_size]", "[y_size]", "[z_size]")]
    samples = numpy.frombuffer(data, dtype="<f4", offset=pos, count=n[0] * n[1] * n[2])
    return n, samples.reshape(n[2], n[1], n[0])  # x fastest: [z][y][x]


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit("usage: df3_to_vdb.py IN.df3 OUT.vdb x0,y0,z0,x1,y1,z1 [GRID]")
    n, zyx = read_float_df3(sys.argv[1])
    lo_hi = [float(v) for v in sys.argv[3].split(",")]
    lo, hi = lo_hi[:3], lo_hi[3:]
    size = [(hi[a] - lo[a]) / n[a] for a in range(3)]
    grid = vdb.FloatGrid(0.0)
    grid.copyFromArray(numpy.ascontiguousarray(zyx.transpose(2, 1, 0)), ijk=(0, 0, 0), tolerance=0.0)  # [x][y][z]
    # OpenVDB's matrices act on row vectors: the translation is the last row.
    grid.transform = vdb.createLinearTransform([[size[0], 0, 0, 0], [0, size[1], 0, 0], [0, 0, size[2], 0],
                                                [lo[0] + size[0] / 2, lo[1] + size[1] / 2, lo[2] + size[2] / 2, 1]])
    grid.name = sys.argv[4] if len(sys.argv) == 5 else "density"
    grid.gridClass = vdb.GridClass.FOG_VOLUME
    vdb.write(sys.argv[2], grids=[grid])


main()
