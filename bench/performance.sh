#!/usr/bin/env bash
# Writes docs/performance.md: runs the benchmarks and prints their tables under a header that
# says when (date), what (commit) and where (CPU, cores, load) they were measured.
#
#   bench/performance.sh [--build DIR] [--out FILE] [--quick] [--only NAME[,NAME...]]
#
#   --build DIR   the build tree (default build/); its bin/povray, bin/hfvox and test tools
#   --out FILE    default docs/performance.md (written atomically: a temporary, then renamed)
#   --quick       fewer repeats and the accuracy benchmark's quick sweep (minutes, not an hour)
#   --only LIST   only these sections (names below), e.g. --only voxelize,render
#
# Each section runs one benchmark script of bench/; a script that prints markdown (its first
# line a "### " title) is copied as it is, any other output goes in a text block. A section whose
# script fails says so and the page is still written. Measurements that take hours or need a
# special machine (fuzzing campaigns, a clean-clone CI run) are recorded by hand in
# bench/recorded/*.md, each with its own date and command, and copied in at the end.
# Ratios are from one run of each script (baseline and candidate interleaved); absolute times
# depend on the machine and its load, which the header records.
set -uo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$repo/build out=$repo/docs/performance.md quick=0 only=""
while [ $# -gt 0 ]; do
  case $1 in
    --build) build=$(cd "${2:?}" && pwd); shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --quick) quick=1; shift ;;
    --only) only=",${2:?},"; shift 2 ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "performance: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
bin=$build/bin povray=$build/bin/povray hfvox=$build/bin/hfvox volumes=$build/volumes
for f in "$povray" "$hfvox"; do [ -x "$f" ] || { echo "performance: no $f: build first (./setup.sh)" >&2; exit 1; }; done
repeat=3; [ $quick -eq 1 ] && repeat=1

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
page=$tmp/page.md

wanted() { [ -z "$only" ] || [[ $only == *",$1,"* ]]; }

# section NAME "TITLE" "WHAT IT MEASURES" COMMAND...: runs the command, copies its output in.
section() {
  local name=$1 title=$2 what=$3; shift 3
  wanted "$name" || return 0
  echo "performance: $name: $*" >&2
  local log=$tmp/$name.log start end
  start=$(date +%s)
  (cd "$repo" && "$@") >"$log" 2>&1
  local rc=$?
  end=$(date +%s)
  {
    printf '## %s\n\n%s\n\n' "$title" "$what"
    printf 'Command: `%s` (%d s).\n\n' "$(printf '%s ' "$@" | sed "s|$repo/||g; s| $||")" $((end - start))
    if [ $rc -ne 0 ]; then printf '**The benchmark failed (exit %d); its last lines:**\n\n' $rc; fi
    if [ $rc -eq 0 ] && head -n 1 "$log" | grep -q '^### '; then cat "$log"
    else printf '```text\n'; tail -n 60 "$log" | sed "s|$repo/||g; s/\x1b\[[0-9;]*m//g"; printf '```\n'; fi
    printf '\n'
  } >>"$page"
}

commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$repo" diff --quiet HEAD 2>/dev/null || commit="$commit (with uncommitted changes)"
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
cat >"$page" <<HEAD
# Performance

Written by \`bench/performance.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC'), at commit $commit, on
${cpu:-an unknown CPU} with $(nproc) cores and $(free -g | awk '/^Mem:/ {print $2}') GiB of memory (load average
$(cut -d' ' -f1-3 /proc/loadavg) when it started). Run it again to measure your own machine:
\`bench/performance.sh\` (about an hour; \`--quick\` for a rougher page in minutes).

Times are wall-clock seconds unless a table says otherwise; "trace" is POV-Ray's own Trace Time
(parsing and reading volumes excluded); ratios compare runs made in the same script, one after
the other, so that the machine's load touches both.

HEAD

section interp "The interpreter" \
  "hfvox's tape evaluator on the thesis's steam at 200³ points, against a hand-written C++ model on the same library kernels, on one and two threads (Google Benchmark, CPU time)." \
  "$bin/bench_interp" --benchmark_repetitions=$repeat --benchmark_report_aggregates_only=true --benchmark_color=false
section voxelize "Voxelizing: adaptive against dense, one thread and two" \
  "\`hfvox voxelize\` end to end as a user runs it (wall time, start-up subtracted), every model of models/ at 200³ to a float DF3, then the steam at 1000³ to OpenVDB and to a float DF3 (peak memory by GNU time)." \
  bench/voxelize/end_to_end.sh "$hfvox" 200 $((repeat * 2 + 1)) 1000
section media "The cartoon against stock media" \
  "The steam cartoon (npr_threshold, exact crossings) against the same volume drawn with stock media: the thesis's scattering settings and emission only, per pixel." \
  bench/render/threshold_vs_media.sh "$povray" "$volumes"
section strokes "The stroke pass" \
  "The stroke pass's own time next to the trace of the steam strokes at 640×480." \
  bench/render/strokes_cost.sh "$povray" "$volumes"
section brushes "Stroke styles and colour auto" \
  "The stroke pass of each style next to the trace; colour auto against a fixed colour (rays traced)." \
  bench/render/brush_cost.sh "$povray" "$volumes"
section lit "Lit cartoon levels" \
  "tones 2 and cast shadows against the unlit cartoon, and per pixel against stock media with the thesis's settings." \
  bench/render/lit_cost.sh "$povray" "$volumes" 320 240 40 30 $repeat
section smooth "Smooth edges" \
  "edges smooth against edges hard, and against +A supersampling reaching the same border error on the analytic cone." \
  bench/render/smooth_edges_cost.sh "$povray" "$volumes" "$build/tests/bin/make_volume" "$build/tests/bin/cone_border_error" $repeat "$tmp/smooth"
section auto "Automatic thresholds" \
  "What auto 5 costs before tracing, by method, on the steam's 200³ file." \
  bench/render/auto_thresholds_cost.sh "$povray" "$volumes" $repeat
section effects "Only the effects a scene calls for" \
  "A stock media scene in Debian's povray and in ours; the cartoon with scattering and lights it does not use; the optimizer's effect on the tape." \
  bench/render/effects.sh "$povray" /usr/bin/povray "$hfvox" "$volumes" "$build/povray/pristine/distribution/scenes" $repeat
section direct "Drawing the function itself" \
  "The steam cartoon traced from steam.hf itself against the same cartoon of its 200³ float DF3, and against voxelizing at 400³ and rendering that." \
  bench/render/direct_vs_voxels.sh "$povray" "$hfvox" "$volumes" "$build/tests/bin/imgcmp"
section two_threads "Two threads against one" \
  "The long voxelize jobs (the steam at 1000³ to OpenVDB and to a float DF3, at 2000³ to OpenVDB: wall time as a user waits, CPU time and page faults) and the renders (trace time, and the stroke pass after it), one thread and two alternating; cores busy is CPU time over wall time." \
  bench/two_threads.sh "$povray" "$hfvox" "$volumes" $repeat
section render_command "One command: hfvox render" \
  "\`hfvox render models/steam.hf\` at 640×480 end to end against POV-Ray rendering the scene it wrote by hand; its start-up overhead; \`hfvox info --bounds\` of the steam." \
  bench/render/hfvox_render_cost.sh "$hfvox" "$povray" $((repeat + 2))
section ink "Pen and ink" \
  "Silhouettes and suggestive contours against the plain cartoon, hatching against the lit cartoon without it, on the steam at 640×480 (CPU seconds of the trace plus the frame pass)." \
  bench/render/ink_cost.sh "$povray" "$volumes" --repeat $repeat
if wanted coherence; then
  section coherence "Frame coherence" \
    "Mean change between consecutive frames of a camera turn (1 and 5 degrees per frame) and of the rising smoke, for every drawing method, pen and ink included (tools/coherence)." \
    bash -c 'tools/coherence --out "$1" >/dev/null && cat "$1/coherence.md"' coherence "$tmp/coherence"
fi
if wanted fuzz && [ -x "$repo/build-fuzz/fuzz/bin/fuzz_compile" ]; then
  section fuzz "Fuzzing speed" \
    "Inputs per second of each libFuzzer target over 15 s from its seeds and kept corpus (fuzz/run.sh TARGET 15, the clang build of ./test.sh)." \
    bash -c 'for t in compile evaluate interval df3 povray_density_file slice_stack; do printf "fuzz_%s: " "$t"; fuzz/run.sh "fuzz_$t" 15 2>&1 | grep "DONE" | grep -o "cov: [0-9]*.*exec/s: [0-9]*" | tail -n 1 || echo "failed"; done'
fi
if wanted vdb; then
  mkdir -p "$tmp/vdb"
  "$hfvox" voxelize "$repo/models/steam.hf" -o "$tmp/vdb/steam.vdb" --res 1000 --bbox -8,-8,-8,8,8,8 --format vdb --range 0,0.25 --quiet &&
    mkdir -p "$tmp/df3" && cp "$volumes/steam.df3" "$volumes/steam.inc" "$tmp/df3/"
  section vdb "OpenVDB grids" \
    "The steam cartoon from a sparse 1000³ OpenVDB grid against the 200³ float DF3 at 640×480: trace time and peak memory." \
    bench/render/vdb_vs_df3.sh "$povray" "$tmp/vdb/steam.vdb" "$tmp/df3/steam.df3" 640 480 $repeat
fi
if [ "$(id -u)" -eq 0 ]; then
  section cluster "Frames on a one-node Slurm cluster" \
    "An 8-frame camera turn through render-frames --slurm --max-running 2 against GNU parallel -j2 of the same frames." \
    bench/cluster/slurm_vs_parallel.sh "$povray" "$hfvox" $repeat "$build/tests/bin/imgcmp"
fi
accuracy_args=(--build "$build" --povray "$povray" --out "$tmp/accuracy")
[ $quick -eq 1 ] && accuracy_args=(--quick "${accuracy_args[@]}")
section accuracy "What accuracy costs in time" \
  "Voxel resolution, sample width, interpolation and crossing method swept on the steam, the thin smoke and an analytic cone: time against the share of pixels off (docs/accuracy.png is this sweep's plot)." \
  bench/accuracy/run.sh "${accuracy_args[@]}"

for f in "$repo"/bench/recorded/*.md; do
  [ -f "$f" ] || continue
  { cat "$f"; printf '\n'; } >>"$page"
done

mkdir -p "$(dirname "$out")"
cp "$page" "$out.tmp.$$" && sync "$out.tmp.$$" && mv -f "$out.tmp.$$" "$out" || { rm -f "$out.tmp.$$"; echo "performance: cannot write $out" >&2; exit 1; }
echo "performance: wrote $out" >&2
