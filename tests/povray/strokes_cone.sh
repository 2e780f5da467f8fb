#!/usr/bin/env bash
# npr_strokes on the analytic cone volume: the strokes lie on the two level circles (radius 80
# and 50 px around the image centre), both circles are drawn all round, and the paper between
# and inside them stays white (no bands without npr_threshold).
#   strokes_cone.sh POVRAY MAKE_VOLUME IMGDARK SCENES OUT [povray options]
# (HFNPR_CONE_SCENE picks another scene of SCENES: cone_outline.pov checks npr_threshold's outline.)
set -euo pipefail
povray=$1 make_volume=$2 imgdark=$3 scenes=$4 out=$5
shift 5
scene=${HFNPR_CONE_SCENE:-cone_strokes.pov}
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 float
"$povray" +I"$scenes/$scene" +Ostrokes.png +W240 +H240 -D -P +FN8 "$@" >render.log 2>&1 || { tail -20 render.log; exit 1; }
"$imgdark" strokes.png 0.5 >dark.txt
awk '
  { dx = $1 + 0.5 - 120; dy = $2 + 0.5 - 120; r = sqrt(dx * dx + dy * dy); n++
    if (r > 76 && r < 84) { outer++; a = atan2(dy, dx); q[int((a + 3.15) / 0.7854)]++ }
    else if (r > 46 && r < 54) inner++
    else stray++ }
  END {
    printf "%d dark pixels: %d on the outer circle, %d on the inner, %d elsewhere\n", n, outer, inner, stray
    if (outer < 2 * 3.14 * 80 * 0.8) { print "FAIL: the outer circle is not drawn all round"; exit 1 }
    if (inner < 2 * 3.14 * 50 * 0.8) { print "FAIL: the inner circle is not drawn all round"; exit 1 }
    for (i = 0; i < 8; i++) if (q[i] < 40) { print "FAIL: octant " i " of the outer circle has no stroke"; exit 1 }
    if (stray > 0.02 * n) { print "FAIL: strokes away from the level contours"; exit 1 }
    print "PASS" }' dark.txt
