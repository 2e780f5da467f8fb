#!/usr/bin/env bash
# Benchmark (issue 16): the stroke pass of each stroke style next to the trace time of the same
# scene (scenes/steam_brushes.pov at 640x480; bar: at most 25% of the trace), and `colour auto`
# against a fixed colour (scenes/steam_colour_auto.pov): the same number of rays (POV-Ray's
# "Rays:" statistic; bar: equal) and the trace times of both.
# The pass reports its own time when HFNPR_STATS is set; the trace time is POV-Ray's "Trace Time".
#   brush_cost.sh POVRAY VOLUMES_DIR [W H]
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2") w=${3:-640} h=${4:-480}
here=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0

render() {  # render SCENE NAME OPTIONS...: leaves $out/NAME.log
  local scene=$1 name=$2; shift 2
  HFNPR_STATS=1 "$povray" +I"$here/scenes/$scene" +O"$out/$name.png" +W"$w" +H"$h" -D -P +WT2 \
    +L"$volumes" "$@" >"$out/$name.log" 2>&1 || { tail -n 20 "$out/$name.log" >&2; exit 1; }
}
trace_time() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$out/$1.log" | tail -n 1; }
pass_ms() { tr '\r' '\n' <"$out/$1.log" | sed -n 's/.*hfnpr: stroke pass \([0-9.]*\) ms.*/\1/p' | tail -n 1; }
rays() { tr '\r' '\n' <"$out/$1.log" | sed -n 's/^ *Rays: *\([0-9]*\).*/\1/p' | tail -n 1; }

styles=(plain taper jitter pencil ink chalk image_brush)
for i in "${!styles[@]}"; do
  render steam_brushes.pov "${styles[$i]}" Declare=Steam_Style="$i"
  awk -v name="${styles[$i]}" -v t="$(trace_time "${styles[$i]}")" -v p="$(pass_ms "${styles[$i]}")" -v w="$w" -v h="$h" 'BEGIN {
    share = (p / 1000) / t
    printf "steam_brushes %-11s %dx%d: trace %.3f s, stroke pass %.1f ms = %.2f%% of the trace (bar <= 25%%)\n", name, w, h, t, p, 100 * share
    exit share <= 0.25 ? 0 : 1 }' || fail=1
done

render steam_colour_auto.pov fixed Declare=Steam_Auto=0
render steam_colour_auto.pov auto Declare=Steam_Auto=1
awk -v rf="$(rays fixed)" -v ra="$(rays auto)" -v tf="$(trace_time fixed)" -v ta="$(trace_time auto)" \
    -v pf="$(pass_ms fixed)" -v pa="$(pass_ms auto)" 'BEGIN {
  printf "steam_colour_auto: rays %d (fixed colour) vs %d (colour auto) (bar: equal); trace %.3f s vs %.3f s; stroke pass %.1f ms vs %.1f ms\n", rf, ra, tf, ta, pf, pa
  exit (rf == ra && rf > 0) ? 0 : 1 }' || fail=1
exit $fail
