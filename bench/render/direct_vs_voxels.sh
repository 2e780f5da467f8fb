#!/usr/bin/env bash
# Benchmark (issue 14): the steam cartoon drawn from the function itself (scenes/steam_direct.pov,
# `density { hyperfun "steam.hf" ... }`) against the same cartoon of the 200^3 float DF3
# (scenes/steam_threshold.pov), and against voxelizing at 400^3 and rendering that volume, all
# at W x H (default 640x480) in one run. Times: POV-Ray's own "Trace Time" (2 threads; parsing,
# which compiles the model and builds the bound grid, is reported separately), and hfvox
# voxelize's wall time (2 threads). Bars: direct trace <= 20x the 200^3 trace (goal 5x), and
# direct parse + trace < voxelize 400^3 + parse (reading the 256 MB file) + trace.
#   direct_vs_voxels.sh POVRAY HFVOX VOLUMES_DIR [W H]
set -euo pipefail
povray=$(readlink -f "$1") hfvox=$(readlink -f "$2") volumes=$(readlink -f "$3") w=${4:-640} h=${5:-480}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT

seconds_of() {  # seconds_of LOG WHAT: POV-Ray's "WHAT Time: ... (S seconds)"
  tr '\r' '\n' <"$1" | sed -n "s/.*$2 Time:.*(\([0-9.]*\) seconds).*/\1/p" | tail -n 1
}
render() {  # render NAME SCENE LIBRARY_DIR: sets parse_s, trace_s
  "$povray" +I"$here/scenes/$2" +O"$out/$1.png" +W"$w" +H"$h" -D -P +WT2 +L"$3" >"$out/$1.log" 2>&1 \
    || { tail -n 20 "$out/$1.log" >&2; exit 1; }
  parse_s=$(seconds_of "$out/$1.log" Parse) trace_s=$(seconds_of "$out/$1.log" Trace)
  printf '%-26s %dx%d: parse %7.3f s, trace %8.3f s\n' "$1" "$w" "$h" "$parse_s" "$trace_s" >&2
}

render direct steam_direct.pov "$volumes"
direct_parse=$parse_s direct_trace=$trace_s
render voxels_200 steam_threshold.pov "$volumes"
v200_trace=$trace_s
mkdir -p "$out/v400"
t0=$(date +%s.%N)
"$hfvox" voxelize "$here/models/steam.hf" -o "$out/v400/steam.df3" --res 400 --bbox -8,-8,-8,8,8,8 \
  --format df3-float --range 0,0.25 --threads 2 --quiet
vox400=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
printf '%-26s: %.3f s wall\n' "hfvox voxelize --res 400" "$vox400" >&2
render voxels_400 steam_threshold.pov "$out/v400"
v400_render=$(awk -v p="$parse_s" -v t="$trace_s" 'BEGIN { print p + t }')
awk -v dp="$direct_parse" -v dt="$direct_trace" -v v2="$v200_trace" -v x4="$vox400" -v v4="$v400_render" 'BEGIN {
  r = dt / v2
  printf "direct trace / 200^3 trace = %.1f (bar <= 20, goal 5)\n", r
  printf "direct parse + trace = %.2f s vs voxelize 400^3 + parse + trace = %.2f s (bar: less)\n", dp + dt, x4 + v4
  ok = r <= 20 && dp + dt < x4 + v4
  print ok ? "PASS" : "FAIL"
  exit ok ? 0 : 1 }'
