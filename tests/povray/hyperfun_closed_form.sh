#!/usr/bin/env bash
# A hyperfun density drawn without voxels has, at every pixel, the level of the closed form,
# except pixels that a level's border passes through: the scene draws concentric discs of
# radius 1 - Tk (level k in grey k/LEVELS over blue, an orthographic view 2.4 units across),
# and level_error --cone-borders counts the pixels off every border that differ.
#   hyperfun_closed_form.sh POVRAY LEVEL_ERROR SCENE LIBRARY_DIR OUT LEVELS T1,T2,... SIZE [povray options]
set -euo pipefail
povray=$1 level_error=$2 scene=$3 library=$4 out=$5 levels=$6 thresholds=$7 size=$8
shift 8
mkdir -p "$out"; cd "$out"
"$povray" +I"$scene" +L"$library" +Olevels.png +W"$size" +H"$size" -D -P File_Gamma=1.0 "$@" >render.log 2>&1 \
  || { tail -20 render.log; exit 1; }
read -r off differing < <("$level_error" "$levels" levels.png --cone-borders "$thresholds")
echo "$differing pixels differ from the closed form, $off of them off every level border"
[ "$off" -eq 0 ] || { echo "FAIL: pixels off the borders have the wrong level"; exit 1; }
echo PASS
