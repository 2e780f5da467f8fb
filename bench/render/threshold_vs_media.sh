#!/usr/bin/env bash
# Benchmark (issue 5): the steam cartoon (npr_threshold, crossing exact) against the same
# volume drawn with stock media, measured in one run. Times are POV-Ray's own "Trace Time"
# (parsing and loading the density file are not in it), per pixel so that the slow thesis
# settings can run on a smaller image.
#
#   threshold_vs_media.sh POVRAY VOLUMES_DIR [W H] [W_THESIS H_THESIS]
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2")
w=${3:-320} h=${4:-240} tw=${5:-80} th=${6:-60}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT

trace_seconds() {  # trace_seconds LOG: POV-Ray's "Trace Time: ... (S seconds)"
  sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | tail -n 1
}
render() {  # render NAME SCENE W H [options]: prints seconds per pixel
  local name=$1 scene=$2 rw=$3 rh=$4; shift 4
  "$povray" +I"$here/scenes/$scene" +O"$out/$name.png" +W"$rw" +H"$rh" -D -P +WT2 +L"$volumes" "$@" \
    >"$out/$name.log" 2>&1 || { tail -n 20 "$out/$name.log" >&2; exit 1; }
  local s; s=$(trace_seconds "$out/$name.log")
  awk -v s="$s" -v n=$((rw * rh)) -v name="$name" -v w="$rw" -v h="$rh" \
    'BEGIN { printf "%-34s %4dx%-4d trace %8.3f s  %10.3f us/pixel\n", name, w, h, s, 1e6 * s / n > "/dev/stderr"; printf "%.9g\n", s / n }'
}

echo "threshold_vs_media: steam volume, 2 threads" >&2
cartoon=$(render cartoon_exact steam_threshold.pov "$w" "$h")
emission=$(render stock_emission_only steam_realistic.pov "$w" "$h" Declare=Steam_Emission_Only=1)
thesis=$(render stock_thesis_settings steam_realistic.pov "$tw" "$th")
awk -v c="$cartoon" -v e="$emission" -v t="$thesis" 'BEGIN {
  printf "ratio per pixel: thesis media settings / cartoon = %.1f (bar >= 100)\n", t / c
  printf "ratio per pixel: emission-only media / cartoon   = %.1f (bar >= 3)\n", e / c
  ok = (t / c >= 100) && (e / c >= 3)
  print ok ? "PASS" : "FAIL"
  exit ok ? 0 : 1 }'
