#!/usr/bin/env bash
# npr_threshold on an analytic volume whose level sets are known in closed form.
# The cone volume d = 1 - 2r (unit cube), scaled to [-1,1]^3, has level k (d >= Tk) a ball of
# radius 1 - Tk; the orthographic camera (2.4 units over the image) sees discs of that radius.
# The test measures each level's disc from its pixel count and compares the radius.
#
#   threshold_cone.sh POVRAY MAKE_VOLUME IMGLEVELS SCENES OUT FORMAT INTERPOLATE CROSSING TOL_PX [extra options]
set -euo pipefail
povray=$1 make_volume=$2 imglevels=$3 scenes=$4 out=$5 format=$6 interp=$7 crossing=$8 tol=$9
shift 9
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 "$format"
size=240
"$povray" +I"$scenes/cone_threshold.pov" +Ocone.png +W$size +H$size -D -P +FN8 \
  Declare=Cone_Interpolate=$interp Declare=Cone_Crossing=$crossing "$@" >render.log 2>&1 || { tail -20 render.log; exit 1; }
"$imglevels" cone.png >levels.txt
# grey colours are the levels (the background is blue); brightest = deepest level
awk -v size=$size -v tol=$tol '
  $2 == $3 && $3 == $4 && $2 > 0 { n++; v[n] = $2; c[v[n]] = $1 }
  END {
    if (n != 3) { printf "FAIL: %d grey levels in the image, expected 3\n", n; exit 1 }
    # sort the three values descending
    for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (v[j] > v[i]) { t = v[i]; v[i] = v[j]; v[j] = t }
    split("0.8 0.5 0.2", T, " ")
    pxPerUnit = size / 2.4; cum = 0; bad = 0
    for (k = 1; k <= 3; k++) {
      cum += c[v[k]]
      r = sqrt(cum / 3.14159265358979) / pxPerUnit
      expect = 1 - T[k]
      dpx = (r - expect) * pxPerUnit
      printf "level T=%s: disc radius %.4f (expected %.4f, %+.2f px)\n", T[k], r, expect, dpx
      if (dpx > tol || dpx < -tol) bad = 1
    }
    if (bad) { print "FAIL: a level disc is off by more than " tol " px"; exit 1 }
    print "PASS"
  }' levels.txt
