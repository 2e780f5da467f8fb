#!/usr/bin/python3
"""vdb_values_equal_eval.py GRID.vdb HFVOX MODEL.hf LO HI: OpenVDB's Python module reads the grid;
at a sample of its active voxels (tiles and leaf voxels) the value equals what `hfvox eval` gives
at the voxel's world position, mapped by the range LO..HI and clamped, as a float."""
import random
import struct
import subprocess
import sys

import pyopenvdb as vdb

path, hfvox, model, lo, hi = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
grid = vdb.read(path, "density")
voxels = [(item.min, item.value) for item in grid.citerOnValues()]  # a tile: its first voxel
if not voxels:
    sys.exit("no active voxel")
random.seed(5)
picked = random.sample(voxels, min(300, len(voxels)))
points = [grid.transform.indexToWorld(ijk) for ijk, _ in picked]
text = "".join("%.17g %.17g %.17g\n" % p for p in points)
out = subprocess.run([hfvox, "eval", model], input=text, capture_output=True, text=True, check=True).stdout.split("\n")


def as_float(x):
    return struct.unpack("f", struct.pack("f", x))[0]


for (ijk, value), line in zip(picked, out):
    fields = [float(v) for v in line.split()]
    value_at_point = 0.0 if fields[0] < 0 else fields[1]  # s[1] counts where f >= 0
    density = (value_at_point - lo) * (1.0 / (hi - lo))  # as hfvox maps a value onto [0, 1]
    expected = as_float(min(1.0, max(0.0, density)))
    if expected != value:
        sys.exit(f"voxel {ijk}: the grid holds {value!r}, hfvox eval gives {expected!r}")
print(f"{len(picked)} active voxels of {len(voxels)} equal hfvox eval")
