#!/usr/bin/env bash
# The camera inside the volume (issue 8, part 2), through the patched POV-Ray. The scene
# camera_inside.pov looks from distance D of the cone's centre: a ray at angle a from the view
# axis reaches level k (a ball of radius Rk = 1 - Tk) when sin a <= Rk / D, so each level is a
# disc of radius tan(asin(Rk / D)) half-widths around the image centre, or the whole image when
# Rk >= D (the camera is inside that level). Checks each level's radius from its pixel count.
#
#   camera_inside.sh POVRAY MAKE_VOLUME IMGLEVELS SCENE OUT D INTERPOLATE TOL_PX
set -euo pipefail
povray=$1 make_volume=$2 imglevels=$3 scene=$4 out=$5 dist=$6 interp=$7 tol=$8
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 float
size=200
"$povray" +I"$scene" +Oinside.png +W$size +H$size -D -P +WT1 File_Gamma=1.0 \
  Declare=Inside_Distance="$dist" Declare=Inside_Interpolate="$interp" >render.log 2>&1 || { tail -20 render.log; exit 1; }
"$imglevels" inside.png >levels.txt
awk -v size=$size -v D="$dist" -v tol="$tol" '
  $2 == $3 && $3 == $4 { level = int($2 * 3 / 255 + 0.5); count[level] += $1; next }
  { count[0] += $1 }
  END {
    split("0.2 0.5 0.8", T, " "); bad = 0; cum = 0; half = size / 2
    for (k = 3; k >= 1; k--) {
      cum += count[k]
      R = 1 - T[k]
      if (R >= D) { expect = -1; desc = "the whole image" }
      else { s = R / D; expect = s / sqrt(1 - s * s) * half; desc = sprintf("a disc of radius %.2f px", expect) }
      if (expect < 0 || expect >= half * sqrt(2)) {  # the disc covers the image corners
        ok = cum == size * size
        printf "level %d (T=%s): %d of %d pixels, expected %s: %s\n", k, T[k], cum, size * size, desc, ok ? "ok" : "FAIL"
      } else if (expect > half - tol) {
        printf "level %d: a disc of %.2f px is clipped by the image: choose another D\n", k, expect; bad = 1; continue
      } else {
        r = sqrt(cum / 3.14159265358979)
        ok = (r - expect <= tol && expect - r <= tol)
        printf "level %d (T=%s): radius %.2f px from %d pixels, expected %s (%+.2f px): %s\n", k, T[k], r, cum, desc, r - expect, ok ? "ok" : "FAIL"
      }
      if (!ok) bad = 1
    }
    if (bad) { print "FAIL: a level seen from inside the volume is not where the closed form puts it"; exit 1 }
    print "PASS"
  }' levels.txt
