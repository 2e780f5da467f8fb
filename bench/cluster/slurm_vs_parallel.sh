#!/usr/bin/env bash
# Benchmark (issue 26): the 8 frames of the camera turn (scenes/steam_turn.pov at 320x240, the
# steam at 200^3 as the README makes it) through a one-node Slurm cluster (tools/local-slurm)
# with `render-frames --slurm --max-running 2 --wait`, against GNU parallel -j2 running the same
# frames on the same machine, each job one `render-frames --range k-k` (the single-frame path a
# Slurm task runs), POV-Ray on one thread in both. Wall time end to end as a user runs each
# command (the Slurm one includes its parse check, the submission, the tasks and the assembly
# job); the best of REPEAT runs of each, alternated, in one run of this script. Target: Slurm
# at most 1.3 x parallel. Prints a markdown section. Needs root (the cluster's slurmd).
#   slurm_vs_parallel.sh [POVRAY] [HFVOX] [REPEAT] [IMGCMP]
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
povray=$(readlink -f "${1:-$here/build/bin/povray}") hfvox=$(readlink -f "${2:-$here/build/bin/hfvox}") repeat=${3:-3}
imgcmp=$(readlink -f "${4:-$here/build/tests/bin/imgcmp}")
[ "$(id -u)" = 0 ] || { echo "slurm_vs_parallel: needs root to start the one-node cluster (slurmd)" >&2; exit 2; }
command -v parallel >/dev/null || { echo "slurm_vs_parallel: GNU parallel is missing (Debian package parallel)" >&2; exit 2; }
work=$(mktemp -d /tmp/slurm-bench.XXXXXX)
cleanup() { "$here/tools/local-slurm" stop "$work/cluster" >/dev/null 2>&1 || true; rm -rf "$work"; }
trap cleanup EXIT
"$here/tools/local-slurm" start "$work/cluster" --watch $$ >/dev/null
export SLURM_CONF=$work/cluster/slurm.conf
cd "$work"
"$hfvox" voxelize "$here/models/steam.hf" -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float \
  --range 0,0.25 --quiet
scene=("$here/scenes/steam_turn.pov" +L"$work" +W320 +H240 +WT1)
rf=$here/tools/render-frames
now() { date +%s.%N; }
best() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
slurm_best="" parallel_best=""
for ((i = 1; i <= repeat; i++)); do
  rm -rf p s
  t0=$(now)
  parallel -j2 "$rf" --povray "$povray" --out p --frames 8 --range {}-{} "${scene[@]}" ::: 1 2 3 4 5 6 7 8 >p.log 2>&1
  t1=$(now)
  "$rf" --povray "$povray" --out s --frames 8 --slurm --max-running 2 --wait "${scene[@]}" >s.log 2>&1 ||
    { cat s.log >&2; exit 1; }
  t2=$(now)
  for k in 1 2 3 4 5 6 7 8; do  # the same pictures (the PNG files differ in their time stamp)
    "$imgcmp" "p/steam_turn000$k.png" "s/steam_turn000$k.png" >/dev/null || { echo "frame $k differs" >&2; exit 1; }
  done
  parallel_best=$(best "$parallel_best" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')")
  slurm_best=$(best "$slurm_best" "$(awk -v a="$t1" -v b="$t2" 'BEGIN { print b - a }')")
done
# Slurm's own delay from a submission to its job's start: an empty job, best of REPEAT. The
# controller starts a batch job at its next scheduling pass (its background loop runs about once
# a second), not when it is submitted; every Slurm run above pays it once, for its array.
start_best=""
for ((i = 1; i <= repeat; i++)); do
  rm -f started
  t0=$(now)
  job=$(sbatch --parsable -o /dev/null --wrap "date +%s.%N > $work/started")
  while [ ! -s started ] && squeue -h -j "$job" 2>/dev/null | grep -q .; do sleep 0.02; done
  [ -s started ] || { echo "slurm_vs_parallel: the empty job $job did not run" >&2; exit 1; }
  start_best=$(best "$start_best" "$(awk -v a="$t0" -v b="$(cat started)" 'BEGIN { print b - a }')")
done
echo "### Frames over Slurm against GNU parallel (8-frame camera turn, 320x240)"
echo
echo '```sh'
echo "parallel -j2 tools/render-frames --out p --frames 8 --range {}-{} scenes/steam_turn.pov +L. +W320 +H240 +WT1 ::: 1 2 3 4 5 6 7 8"
echo "tools/render-frames --out s --frames 8 --slurm --max-running 2 --wait scenes/steam_turn.pov +L. +W320 +H240 +WT1"
echo '```'
echo
echo "The one-node cluster of tools/local-slurm on the benchmark's machine ($(nproc) cores); wall time of each command, best of $repeat runs, alternated."
echo
echo "| how | wall time |"
echo "| --- | --- |"
awk -v p="$parallel_best" -v s="$slurm_best" -v d="$start_best" 'BEGIN {
  printf "| GNU parallel -j2 | %.2f s |\n| Slurm job array, --max-running 2 | %.2f s |\n| ratio Slurm / parallel (target <= 1.3) | %.2f |\n", p, s, s / p
  printf "| Slurm'"'"'s own start delay: sbatch of an empty job to its first line (best of '"$repeat"') | %.2f s |\n", d
  printf "| ratio with that delay taken away | %.2f |\n", (s - d) / p }'
