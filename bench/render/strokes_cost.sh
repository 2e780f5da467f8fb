#!/usr/bin/env bash
# Benchmark (issue 6): the stroke pass's time next to the tracing time for steam_strokes at
# 640x480 (bar: the strokes cost under 10% of the render). The pass reports its own time when
# HFNPR_STATS is set; the trace time is POV-Ray's "Trace Time".
#   strokes_cost.sh POVRAY VOLUMES_DIR [W H]
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2") w=${3:-640} h=${4:-480}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
HFNPR_STATS=1 "$povray" +I"$here/scenes/steam_strokes.pov" +O"$out/s.png" +W"$w" +H"$h" -D -P +WT2 \
  +L"$volumes" >"$out/log" 2>&1 || { tail -n 20 "$out/log" >&2; exit 1; }
trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$out/log" | tail -n 1)
pass=$(tr '\r' '\n' <"$out/log" | sed -n 's/.*hfnpr: stroke pass \([0-9.]*\) ms.*/\1/p' | tail -n 1)
awk -v t="$trace" -v p="$pass" -v w="$w" -v h="$h" 'BEGIN {
  share = (p / 1000) / t
  printf "steam_strokes %dx%d: trace %.3f s, stroke pass %.1f ms = %.2f%% of the trace (bar < 10%%)\n", w, h, t, p, 100 * share
  exit share < 0.10 ? 0 : 1 }'
