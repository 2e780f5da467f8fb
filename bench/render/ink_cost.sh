#!/usr/bin/env bash
# Benchmark (issue 25): what pen and ink cost on the steam, measured in one run, against baselines
# of the same run:
#   - silhouettes and suggestive contours (scenes/steam_threshold.pov Steam_Lines=1) against the
#     plain cartoon (the same scene without them): target <= 1.5;
#   - hatching of three lit tones, on the screen and on world planes (scenes/steam_lit.pov
#     Steam_Hatch=1 and 2), against the lit cartoon of three tones without it: target <= 1.2;
#   - with --before POVRAY (a build without pen and ink, e.g. main's), the plain cartoon and the
#     lit cartoon by that binary against this one: a scene without lines or hatching costs what
#     it did (target: within the runs' spread).
# Each render runs REPEAT times, the renders of a comparison alternating so that a slow spell of
# a shared machine slows both alike; the fastest run counts (load only ever adds time). Times:
# POV-Ray's trace phase, as its "Trace Time" (wall) and as its CPU seconds (all threads), each
# plus the frame pass that draws lines and hatching after tracing (HFNPR_STATS's "stroke pass",
# on as many threads as the render: its wall time added to the trace time, its CPU time to the
# CPU seconds; POV-Ray's trace figures leave it out), and the wall time of the whole command as a
# user runs it (parsing and reading the volume included). The targets are judged on the trace time, the issue's
# metric; the CPU seconds are shown beside it because on a machine shared with other work the
# wall times of one render vary by a quarter or more, its CPU time by a few percent.
#
#   ink_cost.sh POVRAY VOLUMES_DIR [--size WxH] [--repeat N] [--before POVRAY] [--into FILE]
#
# Prints a markdown section (### title, the command, the table); --into FILE also puts it into
# FILE, replacing the section of the same title (docs/performance.md). Exit 1 when a target is
# missed.
set -euo pipefail
usage() { echo "usage: ink_cost.sh POVRAY VOLUMES_DIR [--size WxH] [--repeat N] [--before POVRAY] [--into FILE]" >&2; exit 2; }
[ $# -ge 2 ] || usage
povray=$(readlink -f "$1") volumes=$(readlink -f "$2"); shift 2
size=640x480 repeat=5 before="" into=""
while [ $# -gt 0 ]; do
  case $1 in
    --size) size=${2:?}; shift 2 ;;
    --repeat) repeat=${2:?}; shift 2 ;;
    --before) before=$(readlink -f "${2:?}"); shift 2 ;;
    --into) into=${2:?}; shift 2 ;;
    *) usage ;;
  esac
done
[[ $size =~ ^([0-9]+)x([0-9]+)$ ]] || usage
w=${BASH_REMATCH[1]} h=${BASH_REMATCH[2]}
[ -f "$volumes/steam.inc" ] || { echo "ink_cost: no steam.inc in $volumes" >&2; exit 2; }
here=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
command_line="bench/render/ink_cost.sh POVRAY VOLUMES --size $size --repeat $repeat${before:+ --before POVRAY_BEFORE}"

# once NAME BINARY SCENE [options]: "CPU_S TRACE_S WALL_S" of one run (the image in NAME.png),
# CPU_S with the frame pass's CPU time added (its wall time from a build that does not print
# it), TRACE_S with its wall time
once() {
  local name=$1 binary=$2 scene=$3; shift 3
  local t0 t1
  t0=$(date +%s.%N)
  HFNPR_STATS=1 "$binary" +I"$here/scenes/$scene" +O"$work/$name.png" +W"$w" +H"$h" -D -P +WT2 +L"$volumes" "$@" \
    >"$work/$name.log" 2>&1 || { tail -n 20 "$work/$name.log" >&2; exit 1; }
  t1=$(date +%s.%N)
  tr '\r' '\n' <"$work/$name.log" >"$work/$name.txt"
  local cpu trace pass pass_cpu
  cpu=$(sed -n '/Trace Time:/,$ s/.*with \([0-9.]*\) CPU-seconds total.*/\1/p' "$work/$name.txt" | head -n 1)
  trace=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$work/$name.txt" | tail -n 1)
  pass=$(sed -n 's/.*hfnpr: stroke pass \([0-9.]*\) ms.*/\1/p' "$work/$name.txt" | tail -n 1)
  pass_cpu=$(sed -n 's/.*hfnpr: stroke pass [0-9.]* ms (\([0-9.]*\) ms CPU).*/\1/p' "$work/$name.txt" | tail -n 1)
  awk -v c="$cpu" -v t="$trace" -v p="${pass:-0}" -v pc="${pass_cpu:-${pass:-0}}" -v a="$t0" -v b="$t1" \
    'BEGIN { printf "%.3f %.3f %.3f\n", c + pc / 1000, t + p / 1000, b - a }'
}
declare -A cpu trace wall
least() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
# compare NAME:BINARY:SCENE:OPTIONS ...: REPEAT rounds, each rendering every case once in turn
compare() {
  local round spec name binary scene options c t s
  for ((round = 0; round < repeat; round++)); do
    for spec in "$@"; do
      IFS=: read -r name binary scene options <<<"$spec"
      # shellcheck disable=SC2086  # the options split into words
      read -r c t s < <(once "$name" "$binary" "$scene" $options)
      cpu[$name]=$(least "${cpu[$name]:-}" "$c")
      trace[$name]=$(least "${trace[$name]:-}" "$t")
      wall[$name]=$(least "${wall[$name]:-}" "$s")
    done
  done
}

compare "plain:$povray:steam_threshold.pov:" "lines:$povray:steam_threshold.pov:Declare=Steam_Lines=1"
compare "lit:$povray:steam_lit.pov:Declare=Steam_Tones=3" \
        "hatch:$povray:steam_lit.pov:Declare=Steam_Tones=3 Declare=Steam_Hatch=1" \
        "hatch_world:$povray:steam_lit.pov:Declare=Steam_Tones=3 Declare=Steam_Hatch=2"
if [ -n "$before" ]; then
  compare "plain_before:$before:steam_threshold.pov:" "plain_again:$povray:steam_threshold.pov:" \
          "lit_before:$before:steam_lit.pov:Declare=Steam_Tones=3" "lit_again:$povray:steam_lit.pov:Declare=Steam_Tones=3"
fi

failed=0
# row LABEL NAME BASE TARGET BASE_LABEL: a table row, the ratios against BASE; TARGET "" for none
row() {
  local label=$1 name=$2 base=$3 target=$4 bc="" bt="" bs=""
  [ -n "$base" ] && bc=${cpu[$base]} bt=${trace[$base]} bs=${wall[$base]}
  awk -v l="$label" -v c="${cpu[$name]}" -v t="${trace[$name]}" -v s="${wall[$name]}" -v bc="$bc" -v bt="$bt" -v bs="$bs" \
      -v bl="$5" -v target="$target" 'BEGIN {
    if (bc == "") { printf "| %s | | %.3f | | %.3f | | %.3f | |\n", l, c, t, s; exit 0 }
    r = t / bt; verdict = target == "" ? "" : (r <= target ? "<= " target ": met" : "<= " target ": MISSED")
    printf "| %s | %s | %.3f | %.2f | %.3f | %.2f | %.3f | %.2f | %s |\n", l, bl, c, c / bc, t, r, s, s / bs, verdict
    exit (target != "" && r > target) ? 1 : 0 }' || failed=1
}
section=$(
  echo "### Pen and ink: what lines and hatching cost on the steam (${w}x${h})"
  echo
  echo "    $command_line"
  echo
  echo "2 threads, the fastest of $repeat alternating runs of each. CPU: the CPU seconds of POV-Ray's trace"
  echo "phase plus the frame pass that draws lines and hatching after it; trace: its Trace Time plus that"
  echo "pass; wall: the whole command (parse, volume). Ratios against the baseline of the same run; the"
  echo "targets are judged on the trace time (the CPU seconds, steadier on a shared machine, beside it)."
  echo
  echo "| render | baseline | CPU s | ratio | trace s | ratio | wall s | ratio | target (trace) |"
  echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  row "plain cartoon (steam_threshold.pov)" plain "" "" ""
  row "silhouettes and suggestive contours" lines plain 1.5 "plain cartoon"
  row "lit cartoon, tones 3 (steam_lit.pov)" lit "" "" ""
  row "hatching fixed to the screen, cross in the darkest" hatch lit 1.2 "lit cartoon"
  row "hatching on world planes, cross in the darkest" hatch_world lit 1.2 "lit cartoon"
  if [ -n "$before" ]; then
    row "plain cartoon, this build" plain_again plain_before "" "plain cartoon, build before pen and ink"
    row "lit cartoon, this build" lit_again lit_before "" "lit cartoon, build before pen and ink"
  fi
  exit $failed
) || failed=1
echo "$section"
if [ -n "$into" ]; then
  title=$(head -n 1 <<<"$section")
  tmp=$(mktemp "$(dirname "$into")/.ink_cost.XXXXXX")
  { [ -f "$into" ] && awk -v t="$title" '$0 == t { skip = 1; next } skip && /^### / { skip = 0 } !skip' "$into"
    echo "$section"; echo; } >"$tmp"
  mv "$tmp" "$into"
fi
exit $failed
