#!/usr/bin/env bash
# edges smooth at one ray per pixel against the analytic pixel coverage of the cone's level
# discs (tests/tools/cone_border_error): on the pixels a border crosses, the mean colour error
# must be at most a quarter of the hard border's (issue 15).
#   smooth_border_error.sh POVRAY MAKE_VOLUME BORDER_ERROR SCENES OUT [povray options]
set -euo pipefail
povray=$1 make_volume=$2 border_error=$3 scenes=$4 out=$5
shift 5
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 float
render() {  # NAME EDGES [povray options]
  local name=$1 edges=$2; shift 2
  "$povray" +I"$scenes/cone_levels.pov" +O"$name.png" +W160 +H160 -D -P +FN16 File_Gamma=1.0 \
    Declare=Cone_Edges="$edges" "$@" >"$name.log" 2>&1 || { tail -20 "$name.log"; exit 1; }
}
render hard 0 "$@"
render smooth 1 "$@"
read -r n_hard hard hard_max < <("$border_error" hard.png 0.2,0.5,0.8)
read -r n_smooth smooth smooth_max < <("$border_error" smooth.png 0.2,0.5,0.8)
echo "border pixels: $n_hard; mean error hard $hard (max $hard_max), smooth $smooth (max $smooth_max)"
awk -v h="$hard" -v s="$smooth" 'BEGIN {
  if (!(h > 0)) { print "FAIL: the hard border has no error to compare with"; exit 1 }
  printf "smooth / hard = %.3f (bar 0.25)\n", s / h
  if (s > 0.25 * h) { print "FAIL: the smooth border is not within a quarter of the hard border error"; exit 1 }
  print "PASS" }'
