# A VDB written by hfvox opens in OpenVDB's own tool (vdb_print) and Python module, and the
# values at its active voxels equal hfvox eval at those positions.
source "$(dirname "$0")/lib.sh"
"$HFVOX" voxelize "$MODELS/steam.hf" -o steam.vdb --res 64 --bbox -8,-8,-8,8,8,8 --format vdb --range 0,0.25 --quiet
vdb_print -l steam.vdb > print.txt || fail "vdb_print cannot read the file"
grep -q "density" print.txt || fail "vdb_print lists no grid 'density'"
/usr/bin/python3 "$CASES/vdb_values_equal_eval.py" steam.vdb "$HFVOX" "$MODELS/steam.hf" 0 0.25 || fail "values differ"
echo PASS
