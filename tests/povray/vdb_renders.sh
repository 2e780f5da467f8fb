#!/usr/bin/env bash
# density_file vdb end to end: pairs of renders that must give identical images.
#
#   vdb_renders.sh cone-like-df3 POVRAY MAKE_VOLUME IMGCMP SCENE OUT [POV-Ray options...]
#       the cone volume (make_volume cone, 48^3 float DF3) and the grid pyopenvdb (Debian's
#       python3-openvdb) writes of it over [-1, 1]^3 (df3_to_vdb.py): SCENE with Cone_Vdb=0 and =1
#   vdb_renders.sh steam-like-df3 POVRAY HFVOX IMGCMP SCENE OUT SCENE_VDB [POV-Ray options...]
#       hfvox voxelize models/steam.hf at 100 x 150 x 100 over -8,-8,-8,8,16,8 as df3-float and as
#       vdb (the box reaches above the plume's top, y = 14, so that no face holds density: up to its
#       faces a DF3 holds its edge samples, where a grid fades to its background): SCENE renders
#       the DF3, SCENE_VDB the grid
#   vdb_renders.sh cone-threads POVRAY MAKE_VOLUME IMGCMP SCENE OUT [POV-Ray options...]
#       the pyopenvdb cone grid: SCENE with Cone_Vdb=1 at +WT1 and at +WT2
# A cartoon of a grid must also have taken the exact search in the grid (HFNPR_STATS).
# VDB_RENDERS_TOLERANCE="--max-diff D --max-fraction F" lets the images differ that much.
set -euo pipefail
kind=$1 povray=$2 tool=$3 imgcmp=$4 scene=$5 out=$6
shift 6
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
mkdir -p "$out"; cd "$out"
render() {  # render NAME SCENE [options]
  local name=$1 scene=$2; shift 2
  HFNPR_STATS=1 "$povray" +I"$scene" +O"$name.png" -D -P +FN8 "$@" >"$name.log" 2>&1 || { tail -20 "$name.log"; exit 1; }
}
cone_volumes() {
  "$tool" cone cone.df3 48 float
  /usr/bin/python3 "$here/df3_to_vdb.py" cone.df3 cone.vdb -1,-1,-1,1,1,1
}
case $kind in
  cone-like-df3)
    cone_volumes
    render a "$scene" +W160 +H160 Declare=Cone_Vdb=0 "$@"
    render b "$scene" +W160 +H160 Declare=Cone_Vdb=1 "$@" ;;
  steam-like-df3)
    scene_vdb=$1; shift
    mkdir -p df3 vdb
    for f in df3-float vdb; do
      dir=${f%-float}
      "$tool" voxelize "$repo/models/steam.hf" -o "$dir/steam.$dir" --res 100,150,100 --bbox -8,-8,-8,8,16,8 \
        --format $f --range 0,0.25 --quiet
    done
    render a "$scene" +W160 +H120 +Ldf3 "$@"
    render b "$scene_vdb" +W160 +H120 +Lvdb "$@" ;;
  cone-threads)
    cone_volumes
    render a "$scene" +W160 +H160 Declare=Cone_Vdb=1 +WT1 "$@"
    render b "$scene" +W160 +H160 Declare=Cone_Vdb=1 +WT2 "$@" ;;
  *) echo "vdb_renders.sh: unknown kind $kind" >&2; exit 2 ;;
esac
if grep -q "npr media density" a.log && ! grep -q "npr media density: vdb grid, exact voxel search" b.log; then
  echo "FAIL: the grid's render did not take the exact search in the grid:"; grep "npr media" b.log; exit 1
fi
# shellcheck disable=SC2086
"$imgcmp" a.png b.png --diff-out diff.png ${VDB_RENDERS_TOLERANCE:-}
