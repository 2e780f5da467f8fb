#!/usr/bin/env bash
# Benchmark (issue 27): two threads against one, for the long voxelize jobs and the renders.
#   * hfvox voxelize of the steam at BIG³ (default 1000) to VDB and to float DF3, and at HUGE³
#     (default 2000) to VDB: wall time as a user waits for it (bash's clock around the command),
#     and the CPU time the process used (user + system, GNU time) with its minor page faults;
#   * the direct steam cartoon at 640x480, the 200³ DF3 cartoon at 1920x1080 and the steam
#     strokes at 640x480: POV-Ray's trace time, and the stroke pass (which runs once, on one
#     thread, after the trace; HFNPR_STATS reports it).
# One thread and two alternate, REPEAT times (default 3), each keeping its fastest run: other
# load only ever adds time. Prints a markdown section; writes nothing but a scratch folder.
#   bench/two_threads.sh POVRAY HFVOX VOLUMES_DIR [REPEAT [BIG [HUGE]]]
set -euo pipefail
povray=$(readlink -f "$1") hfvox=$(readlink -f "$2") volumes=$(readlink -f "$3")
repeat=${4:-3} big=${5:-1000} huge=${6:-2000}
here=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d /tmp/hfvox-two.XXXXXX); trap 'rm -rf "$work"' EXIT
fastest() { printf '%s\n' "$@" | sort -g | head -n 1; }

# voxelize RES FORMAT THREADS: sets wall, cpu (seconds), faults, and tail: the wall time outside
# the sampling itself (its seconds, from hfvox's summary line): start-up, what is written after
# the last sample (the rest of the file, an OpenVDB tree) and the file's fsync
voxelize() {
  local t0 t1
  t0=$EPOCHREALTIME
  /usr/bin/time -f "%U %S %R" -o "$work/time" "$hfvox" voxelize "$here/models/steam.hf" -o "$work/v.$2" \
    --res "$1" --bbox -8,-8,-8,8,8,8 --range 0,0.25 --format "$( [ "$2" = vdb ] && echo vdb || echo df3-float)" \
    --threads "$3" >"$work/vlog" 2>&1 || { cat "$work/vlog" >&2; exit 1; }
  t1=$EPOCHREALTIME
  rm -f "$work/v.$2"
  wall=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }')
  sampling=$(sed -n 's/.* voxels of .* in \([0-9.]*\) s (.*/\1/p' "$work/vlog" | tail -n 1)
  tail=$(awk -v w="$wall" -v s="${sampling:-0}" 'BEGIN { printf "%.3f", w - s }')
  sampling=${sampling:-$wall}
  read -r u s faults <"$work/time"
  cpu=$(awk -v u="$u" -v s="$s" 'BEGIN { printf "%.2f", u + s }')
}

# render SCENE W H THREADS [DECLARE]: sets trace (seconds), pass (ms, or -)
render() {
  HFNPR_STATS=1 "$povray" +I"$here/scenes/$1" +O"$work/r.png" +W"$2" +H"$3" -D -P +FN8 +WT"$4" \
    +L"$volumes" +L"$here/models" ${5:+"$5"} >"$work/log" 2>&1 || { tail -n 20 "$work/log" >&2; exit 1; }
  trace=$(tr '\r' '\n' <"$work/log" | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' | tail -n 1)
  pass=$(tr '\r' '\n' <"$work/log" | sed -n 's/.*hfnpr: stroke pass \([0-9.]*\) ms.*/\1/p' | tail -n 1)
  pass=${pass:--}
}

echo "### Two threads against one"
echo
echo "\`bench/two_threads.sh build/bin/povray build/bin/hfvox build/volumes $repeat $big $huge\`"
echo "(fastest of $repeat runs, one thread and two in turn; $(nproc) cores; $(uptime | sed 's/.*load average: /load average before: /'))"
echo
echo "| job | one thread | two threads | ratio | CPU, one thread | CPU, two threads | cores busy, one / two | outside sampling, one / two | sampling alone, ratio | page faults, one / two |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for job in "$big vdb" "$big df3" "$huge vdb"; do
  read -r res format <<<"$job"
  w1=() w2=() c1=() c2=() f1=() f2=() l1=() l2=() s1=() s2=()
  for _ in $(seq "$repeat"); do
    voxelize "$res" "$format" 1; w1+=("$wall") c1+=("$cpu") f1+=("$faults") l1+=("$tail") s1+=("$sampling")
    voxelize "$res" "$format" 2; w2+=("$wall") c2+=("$cpu") f2+=("$faults") l2+=("$tail") s2+=("$sampling")
  done
  a=$(fastest "${w1[@]}") b=$(fastest "${w2[@]}")
  awk -v r="$res" -v f="$format" -v a="$a" -v b="$b" -v c1="$(fastest "${c1[@]}")" -v c2="$(fastest "${c2[@]}")" \
      -v f1="$(fastest "${f1[@]}")" -v f2="$(fastest "${f2[@]}")" \
      -v l1="$(fastest "${l1[@]}")" -v l2="$(fastest "${l2[@]}")" \
      -v s1="$(fastest "${s1[@]}")" -v s2="$(fastest "${s2[@]}")" 'BEGIN {
    name = f == "vdb" ? "VDB" : "float DF3"
    printf "| `hfvox voxelize` steam %d³ to %s (wall) | %.2f s | %.2f s | %.2f× | %.2f s | %.2f s | %.2f / %.2f | %.2f s / %.2f s | %.2f× | %d / %d |\n",
      r, name, a, b, a / b, c1, c2, c1 / a, c2 / b, l1, l2, s1 / s2, f1, f2 }'
done
for job in "steam_direct.pov 640 480 the direct steam cartoon" "steam_threshold.pov 1920 1080 the 200³ DF3 cartoon" \
           "steam_strokes.pov 640 480 the steam strokes"; do
  read -r scene w h what <<<"$job"
  t1=() t2=() p1=() p2=()
  for _ in $(seq "$repeat"); do
    render "$scene" "$w" "$h" 1; t1+=("$trace") p1+=("$pass")
    render "$scene" "$w" "$h" 2; t2+=("$trace") p2+=("$pass")
  done
  a=$(fastest "${t1[@]}") b=$(fastest "${t2[@]}")
  awk -v n="$what" -v w="$w" -v h="$h" -v a="$a" -v b="$b" 'BEGIN {
    printf "| %s at %dx%d (trace) | %.2f s | %.2f s | %.2f× | | | | | | |\n", n, w, h, a, b, a / b }'
  if [ "${p1[0]}" != - ]; then
    awk -v a="$(fastest "${p1[@]}")" -v b="$(fastest "${p2[@]}")" 'BEGIN {
      printf "| its stroke pass (after the trace) | %.1f ms | %.1f ms | %.2f× | | | | | | |\n", a, b, a / b }'
  fi
done
echo
echo "Cores busy is the CPU time over the wall time. Outside sampling is the wall time minus the"
echo "sampling's own seconds (hfvox's summary line): start-up, what is written after the last sample"
echo "(the rest of a DF3; an OpenVDB tree, merged and written) and the file's fsync, time in which"
echo "at most one thread has work, so a second thread does not shorten it. Sampling alone: the"
echo "ratio of the sampling's own seconds, one thread against two, which that time does not touch."
echo
echo "Targets: each voxelize at least 1.8× (1.7× where memory bandwidth is shown to be the limit); renders 1.9× or better."
