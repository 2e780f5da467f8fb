#!/usr/bin/env bash
# npr_threshold auto N method volume on the analytic cone d = 1 - r (radius 1): the thresholds
# POV-Ray prints equal the closed form T_k = 1 - ((N+1-k)/(N+1))^(1/3) (equal shares of the
# ball's volume) within the voxel discretisation, for a density file of any kind and
# interpolation, or for POV-Ray's spherical pattern (a grid of samples in the container).
#   auto_volume_cone.sh POVRAY MAKE_VOLUME SCENES OUT FORMAT|pattern INTERPOLATE N TOLERANCE
# (POV-Ray wraps its messages at 80 columns by inserting a newline: removing the newlines
# gives the message back.)
set -euo pipefail
povray=$1 make_volume=$2 scenes=$3 out=$4 format=$5 interp=$6 n=$7 tol=$8
mkdir -p "$out"; cd "$out"
pattern=0
if [ "$format" = pattern ]; then pattern=1; else "$make_volume" cone cone.df3 64 "$format"; fi
"$povray" +I"$scenes/cone_levels.pov" +Ocone.png +W16 +H16 -D -P +FN8 Declare=Cone_Auto="$n" \
  Declare=Cone_Method=0 Declare=Cone_Interpolate="$interp" Declare=Cone_Pattern=$pattern >render.log 2>&1 \
  || { tail -20 render.log; exit 1; }
line=$(tr -d '\n' <render.log | grep -o "npr_threshold auto $n method volume: [^(]*") || { echo "FAIL: no thresholds in the render log"; tail -20 render.log; exit 1; }
echo "$line"
awk -v n="$n" -v tol="$tol" -v line="$line" 'BEGIN {
  sub(/.*: /, "", line); m = split(line, t, ", ")
  if (m != n) { printf "FAIL: %d thresholds, expected %d\n", m, n; exit 1 }
  bad = 0
  for (k = 1; k <= n; k++) {
    expect = 1 - ((n + 1 - k) / (n + 1)) ^ (1 / 3)
    printf "T%d = %.5f, closed form %.5f (%+.5f)\n", k, t[k], expect, t[k] - expect
    if (t[k] - expect > tol || expect - t[k] > tol) bad = 1
  }
  if (bad) { print "FAIL: a threshold is off the closed form by more than " tol; exit 1 }
  print "PASS" }'
