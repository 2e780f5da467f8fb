#!/usr/bin/python3
"""vdb_compare.py A.vdb B.vdb: the two files' 'density' grids are the same tree (leaf nodes,
active tiles, active voxels and their values), read with OpenVDB's Python module."""
import sys

import pyopenvdb as vdb


def content(path):
    grid = vdb.read(path, "density")
    values = {}
    for item in grid.citerOnValues():
        values[(item.min, item.max)] = item.value
    return grid.activeVoxelCount(), grid.leafCount(), values


a, b = content(sys.argv[1]), content(sys.argv[2])
if a[0] != b[0] or a[1] != b[1]:
    sys.exit(f"active voxels {a[0]} vs {b[0]}, leaf nodes {a[1]} vs {b[1]}")
if a[2] != b[2]:
    diff = [k for k in a[2] if b[2].get(k) != a[2][k]][:5]
    sys.exit(f"active values differ, e.g. at {diff}")
print(f"same grid: {a[0]} active voxels in {a[1]} leaf nodes")
