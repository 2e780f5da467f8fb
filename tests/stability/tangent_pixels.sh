#!/usr/bin/env bash
# Rays tangent to an isosurface, through the patched POV-Ray: the cone's level spheres (bench/
# accuracy/cone_accuracy.pov, orthographic) are grazed by the rays at each disc's rim. With
# crossing exact every pixel must have the closed-form level except within MAX_PX of a level
# boundary (no flicker of single pixels at the rims), measured by accuracy_level_error.
#
#   tangent_pixels.sh POVRAY MAKE_VOLUME LEVEL_ERROR SCENE OUT INTERPOLATE MAX_PX MAX_SHARE
set -euo pipefail
povray=$1 make_volume=$2 level_error=$3 scene=$4 out=$5 interp=$6 max_px=$7 max_share=$8
mkdir -p "$out"; cd "$out"
"$make_volume" cone vol.df3 64 float
"$povray" +I"$scene" +Ocone.png +W240 +H240 -D -P +WT1 File_Gamma=1.0 \
  Declare=Acc_Interpolate="$interp" Declare=Acc_Crossing=0 >render.log 2>&1 || { tail -20 render.log; exit 1; }
read -r share disp disc < <("$level_error" 3 cone.png --cone 0.2,0.5,0.8)
echo "pixels whose level differs from the closed form: $share; largest boundary displacement $disp px; disc radius error $disc px"
awk -v s="$share" -v d="$disp" -v ms="$max_share" -v md="$max_px" 'BEGIN {
  if (s == "" || d > md || s > ms) { print "FAIL: more than " md " px or a share above " ms; exit 1 }
  print "PASS" }'
