#!/usr/bin/env bash
# Benchmark (issue 14): the steam cartoon drawn from a large sparse OpenVDB grid against the float
# DF3 cartoon at the same image size, measured in one run. Times are POV-Ray's own "Trace Time"
# (parsing and reading the volume are not in it); memory is the whole command's peak resident
# set (GNU time's "Maximum resident set size"), reading and parsing included.
# Each render runs REPEAT times (default 3), alternating, and the fastest trace of each counts
# (a shared machine's load only ever adds time).
# Bars: trace time of the grid within 2x of the DF3's, peak memory of the grid's render under
# 1.5 GiB (issue 14's target for a 1000^3 steam grid against the 200^3 DF3).
#
#   vdb_vs_df3.sh POVRAY STEAM.vdb STEAM.df3 [W H [REPEAT]]
#
# Each file has its steam.inc beside it (hfvox voxelize ... -o DIR/steam.vdb --format vdb, and
# -o DIR/steam.df3 --format df3-float, both with --range 0,0.25); the grid is drawn by
# scenes/steam_vdb.pov, the DF3 by scenes/steam_threshold.pov (the same levels and view).
set -euo pipefail
povray=$(readlink -f "$1") vdb=$(readlink -f "$2") df3=$(readlink -f "$3")
w=${4:-640} h=${5:-480} repeat=${6:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
for f in "$vdb" "$df3"; do
  [ -f "$(dirname "$f")/steam.inc" ] || { echo "vdb_vs_df3: no steam.inc beside $f" >&2; exit 2; }
done
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT

render() {  # render NAME SCENE DIR: prints "TRACE_SECONDS PEAK_KIB"
  local name=$1 scene=$2 dir=$3
  /usr/bin/time -v "$povray" +I"$here/scenes/$scene" +O"$out/$name.png" +W"$w" +H"$h" -D -P +WT2 +L"$dir" \
    >"$out/$name.log" 2>&1 || { tail -n 20 "$out/$name.log" >&2; exit 1; }
  local s kib
  s=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$out/$name.log" | tail -n 1)
  kib=$(sed -n 's/.*Maximum resident set size (kbytes): *\([0-9]*\).*/\1/p' "$out/$name.log")
  awk -v n="$name" -v s="$s" -v k="$kib" -v w="$w" -v h="$h" \
    'BEGIN { printf "%-10s %dx%d  trace %8.3f s  peak memory %7.1f MiB\n", n, w, h, s, k / 1024 > "/dev/stderr" }'
  echo "$s $kib"
}

echo "vdb_vs_df3: $(basename "$vdb") ($(du -h "$vdb" | cut -f1)) against $(basename "$df3"), 2 threads" >&2
df3_s=inf vdb_s=inf vdb_kib=0
for ((i = 0; i < repeat; ++i)); do
  read -r s _ < <(render df3 steam_threshold.pov "$(dirname "$df3")")
  df3_s=$(awk -v a="$df3_s" -v b="$s" 'BEGIN { print (a == "inf" || b < a) ? b : a }')
  read -r s kib < <(render vdb steam_vdb.pov "$(dirname "$vdb")")
  vdb_s=$(awk -v a="$vdb_s" -v b="$s" 'BEGIN { print (a == "inf" || b < a) ? b : a }')
  vdb_kib=$(( kib > vdb_kib ? kib : vdb_kib ))
done
awk -v d="$df3_s" -v v="$vdb_s" -v k="$vdb_kib" 'BEGIN {
  printf "fastest traces: DF3 %.3f s, grid %.3f s; grid / DF3 = %.2f (bar <= 2)\n", d, v, v / d
  printf "peak memory of the grid render = %.0f MiB (bar < 1536)\n", k / 1024
  ok = (v / d <= 2) && (k / 1024 < 1536)
  print ok ? "PASS" : "FAIL"
  exit ok ? 0 : 1 }'
