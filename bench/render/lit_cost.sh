#!/usr/bin/env bash
# Benchmark (issue 17): what lit cartoon levels cost, measured in one run on the steam volume.
#   1. lit { tones 2 }, no cast shadows, against the unlit cartoon: ratio <= 1.5
#   2. lit { tones 2 cast_shadows on } against the unlit cartoon: ratio <= 4
#   3. the same per pixel against stock media with the thesis's scattering settings
#      (steam_realistic.pov: emission 1 scattering {2, 1} intervals 20 samples 20, 20 method 3,
#      one light): at least 1000 times faster
# The unlit cartoon is scenes/steam_lit.pov with `tones 1` (the cartoon without lit, pixel for
# pixel: same levels, light and container). Times are POV-Ray's "Trace Time" (parsing and loading
# the volume excluded), the best of REPEAT runs; the thesis settings run once, on a smaller image.
#
#   lit_cost.sh POVRAY VOLUMES_DIR [W H] [W_THESIS H_THESIS] [REPEAT]
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2")
w=${3:-320} h=${4:-240} tw=${5:-80} th=${6:-60} repeat=${7:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT

best_trace() {  # best_trace RUNS SCENE W H [options]: best trace seconds of RUNS runs
  local runs=$1 scene=$2 rw=$3 rh=$4; shift 4
  local best=""
  for _ in $(seq "$runs"); do
    "$povray" +I"$here/scenes/$scene" +O"$out/img.png" +W"$rw" +H"$rh" -D -P +WT2 +L"$volumes" "$@" \
      >"$out/log" 2>&1 || { tail -n 20 "$out/log" >&2; exit 1; }
    local s; s=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$out/log" | tail -n 1)
    best=$(awk -v a="$best" -v b="$s" 'BEGIN { print (a == "" || b < a) ? b : a }')
  done
  echo "$best"
}

echo "lit_cost: steam volume, ${w}x${h}, 2 threads, best of $repeat (trace seconds)"
unlit=$(best_trace "$repeat" steam_lit.pov "$w" "$h" Declare=Steam_Tones=1)
lit=$(best_trace "$repeat" steam_lit.pov "$w" "$h")
shadows=$(best_trace "$repeat" steam_lit.pov "$w" "$h" Declare=Steam_Cast_Shadows=1)
thesis=$(best_trace 1 steam_realistic.pov "$tw" "$th")
awk -v u="$unlit" -v l="$lit" -v s="$shadows" -v t="$thesis" -v n=$((w * h)) -v nt=$((tw * th)) \
    -v size="${tw}x${th}" 'BEGIN {
  printf "  unlit cartoon (tones 1)              %8.3f s\n", u
  printf "  lit, tones 2                         %8.3f s  ratio %.2f (bar <= 1.5)\n", l, l / u
  printf "  lit, tones 2, cast shadows           %8.3f s  ratio %.2f (bar <= 4)\n", s, s / u
  printf "  stock media, thesis settings, %s %8.3f s  per pixel %.0f times the cast shadows (bar >= 1000)\n", size, t, (t / nt) / (s / n)
  ok = (l / u <= 1.5) && (s / u <= 4) && ((t / nt) / (s / n) >= 1000)
  print ok ? "PASS" : "FAIL"
  exit ok ? 0 : 1 }'
