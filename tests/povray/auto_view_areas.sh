#!/usr/bin/env bash
# npr_threshold auto 3 method view on the cone: the levels split the pixels the media reaches
# into four equal areas (nothing, 1, 2, 3). The pixels reached are those of POV-Ray's pre-pass
# (128 rays along the longer side, the count it prints) scaled to the image: a little more than
# the disc of radius 1, as interpolation spreads the density by up to a voxel. The pre-pass
# image is coarser than the final one, so each area is allowed 3% of its share.
#   auto_view_areas.sh POVRAY MAKE_VOLUME IMGLEVELS SCENES OUT
# (POV-Ray wraps its messages at 80 columns by inserting a newline: removing the newlines
# gives the message back.)
set -euo pipefail
povray=$1 make_volume=$2 imglevels=$3 scenes=$4 out=$5
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 float
size=160
"$povray" +I"$scenes/cone_levels.pov" +Ocone.png +W$size +H$size -D -P +FN8 File_Gamma=1.0 \
  Declare=Cone_Auto=3 Declare=Cone_Method=2 >render.log 2>&1 || { tail -20 render.log; exit 1; }
line=$(tr -d '\n' <render.log | grep -o "npr_threshold auto 3 method view: [^)]*)") \
  || { echo "FAIL: no thresholds in the render log"; tail -20 render.log; exit 1; }
echo "$line"
prepass=$(sed 's/.*(of \([0-9]*\) pixels reached)/\1/' <<<"$line")
"$imglevels" cone.png >levels.txt
awk -v size=$size -v prepass="$prepass" '
  $2 == $3 && $3 == $4 && $2 > 0 { n++; area[n] = $1; grey[n] = $2 }
  END {
    reached = prepass * (size / 128) ^ 2; share = reached / 4; bad = 0
    if (n != 3) { printf "FAIL: %d grey levels, expected 3\n", n; exit 1 }
    drawn = 0
    for (k = 1; k <= 3; k++) { drawn += area[k]; printf "level of grey %d: %d pixels (share %.0f)\n", grey[k], area[k], share
      if (area[k] > 1.03 * share || area[k] < 0.97 * share) bad = 1 }
    printf "reached, not drawn: %.0f pixels (share %.0f)\n", reached - drawn, share
    if (reached - drawn > 1.03 * share || reached - drawn < 0.97 * share) bad = 1
    if (bad) { print "FAIL: the view levels do not cover equal areas"; exit 1 }
    print "PASS" }' levels.txt
