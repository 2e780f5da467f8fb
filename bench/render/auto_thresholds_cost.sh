#!/usr/bin/env bash
# Benchmark (issue 15): what npr_threshold's `auto 5` costs before tracing, on the steam
# (200^3 float DF3, scenes/steam_threshold.pov at 320x240, 2 threads). Measured in one run:
#   the time POV-Ray spends choosing the thresholds (HFNPR_STATS's "auto thresholds" line),
#   the parse time with the hand-picked thresholds (POV-Ray's "Parse Time": reading the file is
#   itself a pass over the samples, and the exact finder's block bounds another),
#   the trace time (POV-Ray's "Trace Time").
# Bars: volume and otsu choose in at most the hand-picked parse time (one pass over the samples
# and a histogram); view's low-resolution pre-pass costs at most half the trace of the image.
#   auto_thresholds_cost.sh POVRAY VOLUMES [REPEAT]
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2") repeat=${3:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
seconds() { sed -n "s/.*$1 Time:.*(\([0-9.]*\) seconds).*/\1/p" "$2" | tail -n 1; }
best() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
# run NAME [options]: sets parse, trace, chose (ms; "-" without auto), the best of REPEAT runs
run() {
  local name=$1; shift
  parse="" trace="" chose=""
  for ((i = 0; i < repeat; i++)); do
    HFNPR_STATS=1 "$povray" +I"$here/scenes/steam_threshold.pov" +O"$work/$name.png" +W320 +H240 -D -P +WT2 \
      +L"$volumes" "$@" >"$work/$name.log" 2>&1 || { tail -n 20 "$work/$name.log" >&2; exit 1; }
    parse=$(best "$parse" "$(seconds Parse "$work/$name.log")")
    trace=$(best "$trace" "$(seconds Trace "$work/$name.log")")
    local c; c=$(sed -n 's/^hfnpr: auto thresholds \([0-9.]*\) ms/\1/p' "$work/$name.log")
    [ -n "$c" ] && chose=$(best "$chose" "$c")
  done
  printf "%-14s parse %7.3f s  trace %7.3f s  choosing %9s ms  %s\n" "$name" "$parse" "$trace" "${chose:--}" \
    "$(tr -d '\n' <"$work/$name.log" | grep -o 'auto 5 method [a-z]*: [^)]*)' || true)"
}
run hand_picked; plain_parse=$parse plain_trace=$trace
run auto_volume Declare=Steam_Auto=5 Declare=Steam_Method=0; volume_ms=$chose
run auto_otsu Declare=Steam_Auto=5 Declare=Steam_Method=1; otsu_ms=$chose
run auto_view Declare=Steam_Auto=5 Declare=Steam_Method=2; view_ms=$chose
awk -v p="$plain_parse" -v t="$plain_trace" -v v="$volume_ms" -v o="$otsu_ms" -v w="$view_ms" 'BEGIN {
  printf "volume: %.1f ms = %.2f of the hand-picked parse (bar <= 1)\n", v, v / 1000 / p
  printf "otsu:   %.1f ms = %.2f of the hand-picked parse (bar <= 1)\n", o, o / 1000 / p
  printf "view:   %.1f ms = %.2f of the trace at 320x240 (bar <= 0.5)\n", w, w / 1000 / t
  ok = v / 1000 <= p && o / 1000 <= p && w / 1000 <= 0.5 * t
  print ok ? "PASS" : "FAIL"; exit ok ? 0 : 1 }'
