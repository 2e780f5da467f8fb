#!/usr/bin/env bash
# Benchmark (issue 15): what npr_threshold's `edges smooth` costs against `edges hard` at the
# same image size, and against +A supersampling (method 1, no jitter, every border pixel
# supersampled R x R) reaching the same border error. Times are POV-Ray's own "Trace Time"
# (2 threads, the best of REPEAT runs: the machine is shared; hard and smooth runs alternate);
# border errors are the mean colour error on the pixels a border crosses, against the analytic
# pixel coverage of the cone's level discs (tests/tools/cone_border_error, the scene
# tests/povray/scenes/cone_levels.pov).
#
#   smooth_edges_cost.sh POVRAY VOLUMES MAKE_VOLUME BORDER_ERROR [REPEAT] [OUT]
#
# Writes OUT/smooth_edges.csv (default OUT: <repo>/out) and prints the table and the bars:
#   smooth / hard trace time <= 1.15 on the steam (640x480) and on the cone (320x320);
#   trace time of the cheapest +A that reaches smooth's border error / smooth's >= 4
#   (if even 4x4 does not reach it, the ratio against 4x4 is a lower bound).
set -euo pipefail
povray=$(readlink -f "$1") volumes=$(readlink -f "$2") make_volume=$(readlink -f "$3") border_error=$(readlink -f "$4")
repeat=${5:-3}
here=$(cd "$(dirname "$0")/../.." && pwd)
outdir=$(mkdir -p "${6:-$here/out}" && cd "${6:-$here/out}" && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cd "$work"
"$make_volume" cone cone.df3 64 float

trace_seconds() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$1" | tail -n 1; }
minimum() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
# render_once NAME SCENE W H [options]: the trace time of one run (the image in NAME.png)
render_once() {
  local name=$1 scene=$2 w=$3 h=$4; shift 4
  "$povray" +I"$scene" +O"$name.png" +W"$w" +H"$h" -D -P +WT2 +FN16 File_Gamma=1.0 +L"$volumes" "$@" \
    >"$name.log" 2>&1 || { tail -n 20 "$name.log" >&2; exit 1; }
  trace_seconds "$name.log"
}
# render NAME SCENE W H [options]: the best trace time of REPEAT runs
render() {
  local best="" i
  for ((i = 0; i < repeat; i++)); do best=$(minimum "$best" "$(render_once "$@")"); done
  echo "$best"
}
# pair PREFIX SCENE W H HARD_OPTIONS SMOOTH_OPTIONS: "hard smooth", the best trace times of
# REPEAT runs of each, alternating so that a slow spell of the machine slows both alike (images
# PREFIXhard.png and PREFIXsmooth.png)
pair() {
  local prefix=$1 scene=$2 w=$3 h=$4 hard=$5 smooth=$6 bh="" bs="" i
  for ((i = 0; i < repeat; i++)); do
    # shellcheck disable=SC2086  # the option lists split into words
    bh=$(minimum "$bh" "$(render_once "${prefix}hard" "$scene" "$w" "$h" $hard)")
    # shellcheck disable=SC2086
    bs=$(minimum "$bs" "$(render_once "${prefix}smooth" "$scene" "$w" "$h" $smooth)")
  done
  echo "$bh $bs"
}

cone=$here/tests/povray/scenes/cone_levels.pov
echo "setting,rays_per_border_pixel,trace_s,border_pixels,mean_border_error,max_border_error" >smooth_edges.csv
row() {  # NAME RAYS TRACE_S: one cone row (its image NAME.png)
  read -r n mean max < <("$border_error" "$1.png" 0.2,0.5,0.8)
  echo "$1,$2,$3,$n,$mean,$max" >>smooth_edges.csv
}
read -r cone_hard cone_smooth < <(pair "" "$cone" 320 320 Declare=Cone_Edges=0 Declare=Cone_Edges=1)
row hard 1 "$cone_hard"
row smooth 1 "$cone_smooth"
for r in 2 3 4; do
  t=$(render "hard_aa_${r}x${r}" "$cone" 320 320 Declare=Cone_Edges=0 +A0.0 +AM1 +R$r -J)
  row "hard_aa_${r}x${r}" $((r * r)) "$t"
done

read -r steam_hard steam_smooth < <(pair steam_ "$here/scenes/steam_threshold.pov" 640 480 "" Declare=Steam_Edges_Smooth=1)
echo "steam_hard_640x480,1,$steam_hard,-,-,-" >>smooth_edges.csv
echo "steam_smooth_640x480,1,$steam_smooth,-,-,-" >>smooth_edges.csv
cp smooth_edges.csv "$outdir/smooth_edges.csv"

awk -F, 'NR == 1 { next }
  { name[NR] = $1; rays[NR] = $2; t[NR] = $3; err[NR] = $5; idx[$1] = NR }
  END {
    printf "%-22s %6s %9s %12s %9s\n", "setting", "rays", "trace_s", "border_err", "err/hard"
    h = err[idx["hard"]]
    for (i = 2; i <= NR; i++)
      printf "%-22s %6s %9.3f %12s %9s\n", name[i], rays[i], t[i], err[i], err[i] == "-" ? "-" : sprintf("%.3f", err[i] / h)
    s = idx["smooth"]; ok = 1
    r = t[s] / t[idx["hard"]]; printf "cone:  smooth / hard trace time = %.3f (bar <= 1.15)\n", r; ok = ok && r <= 1.15
    r = t[idx["steam_smooth_640x480"]] / t[idx["steam_hard_640x480"]]
    printf "steam: smooth / hard trace time = %.3f (bar <= 1.15)\n", r; ok = ok && r <= 1.15
    reach = ""
    for (k = 2; k <= 4; k++) { j = idx["hard_aa_" k "x" k]; if (reach == "" && err[j] <= err[s]) reach = j }
    if (reach != "") {
      r = t[reach] / t[s]; printf "+A reaching smooth'"'"'s border error: %s, %.3f s: %.1f x smooth'"'"'s time (bar >= 4)\n", name[reach], t[reach], r
    } else {
      j = idx["hard_aa_4x4"]; r = t[j] / t[s]
      printf "no +A up to 4x4 reaches smooth'"'"'s border error (4x4: %s against %s): 4x4 costs %.1f x smooth'"'"'s time (a lower bound; bar >= 4)\n", err[j], err[s], r
    }
    ok = ok && r >= 4
    print ok ? "PASS" : "FAIL"; exit ok ? 0 : 1 }' smooth_edges.csv
