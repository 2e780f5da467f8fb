#!/usr/bin/env bash
# What accuracy costs in time (issue 8, part 1). Sweeps, on the analytic cone volume
# (bench/accuracy/cone.hf, levels known in closed form) and on the steam and thin-smoke models:
#   voxel resolution 50, 100, 200, 400 per axis; sample width df3-8, df3-16, df3-32 (stock,
#   vertex-centred) and df3-float (extended, voxel-centred): hfvox samples each where the
#   renderer looks it up; interpolate 0, 1, 2; crossing exact and crossing sampled N
#   (N = 5, 10, 20, 40, 80).
# Not the full product: sweep A is every resolution x every crossing method (df3-float,
# interpolate 2); sweep B adds interpolate 0 and 1 and sweep C the stock widths, each at every
# resolution with crossing exact. hfvox's evaluator works in double only (no float batches),
# so the precision column is always "double".
#
# For each setting, in the same run: hfvox voxelize's wall time (sampling and writing the file,
# 2 threads), POV-Ray's own "Trace Time" (2 threads; parsing and loading the file are not in
# it), and the error: share of pixels whose level differs and the largest level-boundary
# displacement in pixels (bench/accuracy/level_error.cpp); for the cone against the closed
# form, also the disc-radius error in pixels and the depth error of the centre ray's first
# crossings in voxel units (crossing_depth.cpp, npr's finder on the same volume); for the
# models against the finest setting (400, df3-float, interpolate 2, crossing exact).
#
# The function itself (issue 14): each model is also drawn without voxels (`hyperfun` density,
# Acc_Direct=1), a point of its own whose time is POV-Ray's parse (compiling the model, building
# the bound grid) + trace time; its error is against the closed form on the cone, and against
# the function drawn at a tight value tolerance (1e-7) on the models. Two views of what voxels
# lose: the steam's top through a 4x zoom at each resolution (df3-float, interpolate 2, exact)
# against the tight function (OUT/accuracy_closeup.csv, OUT/accuracy_closeup.png: resolution
# by resolution, left to right, then the function), and the thin shell of thin_shell.hf, a
# level 0.004 units thick (OUT/accuracy_shell.csv, OUT/accuracy_shell.png: the function, then
# each resolution), against its closed form: the pixels off the level's border that differ.
#
# Writes OUT/accuracy.csv, OUT/accuracy.png (gnuplot: share of differing pixels against
# voxelize + render time, one curve per method, Pareto front marked) and prints the tables.
# Without --quick, also the border error of edges smooth / hard / +A (OUT/accuracy_edges.csv).
#
#   bench/accuracy/run.sh [--quick] [--build DIR] [--povray PATH] [--out DIR]
#
# Defaults: --build <repo>/build, --povray <build>/bin/povray, --out <repo>/out. --quick: the
# cone and the steam only, resolutions 50 and 100 (the steam's reference at 200), df3-8 and
# df3-float, interpolate 1 and 2, crossing exact, sampled 10 and 40, smaller images, the close-up
# at 100 only and the thin shell at 200 only; files accuracy_quick*.csv/.png. Exits non-zero
# when a step fails or an error measure is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
quick=0 build="$repo/build" povray="" out="$repo/out"
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --build) build=$2; shift ;;
    --povray) povray=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "run.sh: unknown argument '$1' (usage: run.sh [--quick] [--build DIR] [--povray PATH] [--out DIR])" >&2; exit 2 ;;
  esac
  shift
done
povray=${povray:-$build/bin/povray}
hfvox=$build/bin/hfvox
level_error=$build/bench/bin/accuracy_level_error
crossing_depth=$build/bench/bin/accuracy_crossing_depth
for tool in "$povray" "$hfvox" "$level_error" "$crossing_depth"; do
  [[ -x $tool ]] || { echo "run.sh: $tool is missing: build it first (cmake --build $build)" >&2; exit 2; }
done
command -v gnuplot >/dev/null || { echo "run.sh: gnuplot is missing (Debian package gnuplot-nox)" >&2; exit 2; }
command -v oiiotool >/dev/null || { echo "run.sh: oiiotool is missing (Debian package openimageio-tools)" >&2; exit 2; }

if ((quick)); then
  models=(cone steam) resolutions=(50 100) formats=(df3-8 df3-float) interps=(1 2) crossings=(0 10 40)
  model_ref_res=200 cone_size=120 model_w=160 model_h=120 name=accuracy_quick shell_resolutions=(200) closeup_resolutions=(100)
else
  models=(cone steam thinsmoke) resolutions=(50 100 200 400) formats=(df3-8 df3-16 df3-32 df3-float)
  interps=(0 1 2) crossings=(0 5 10 20 40 80)
  model_ref_res=400 cone_size=240 model_w=320 model_h=240 name=accuracy shell_resolutions=(100 200 400)
  closeup_resolutions=("${resolutions[@]}")
fi
mkdir -p "$out"
work=$(mktemp -d "${TMPDIR:-/tmp}/hfnpr-accuracy.XXXXXX")
trap 'rm -rf "$work"' EXIT
csv=$out/$name.csv
tmpcsv=$work/$name.csv
echo "model,resolution,format,interpolate,crossing,precision,voxelize_s,render_s,differing_share,max_displacement_px,disc_radius_error_px,depth_error_voxels" >"$tmpcsv"

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# model_setup MODEL: hfvox arguments, the scene, the levels and thresholds of each model.
model_setup() {
  case $1 in
    cone) model_file=$here/cone.hf bbox=0,0,0,1,1,1 range=0,1 scene=$here/cone_accuracy.pov
          thresholds=0.2,0.5,0.8 w=$cone_size h=$cone_size ;;
    steam) model_file=$repo/models/steam.hf bbox=-8,-8,-8,8,8,8 range=0,0.25 scene=$here/steam_accuracy.pov
           thresholds=0.05,0.15,0.30,0.45,0.60 w=$model_w h=$model_h ;;
    thinsmoke) model_file=$repo/models/thinsmoke.hf bbox=-8,-8,-8,8,8,8 range=0,0.3 scene=$here/thinsmoke_accuracy.pov
               thresholds=0.02,0.08,0.16,0.26 w=$model_w h=$model_h ;;
  esac
  levels=$(awk -F, '{ print NF }' <<<"$thresholds")
}

# voxelize RES FORMAT: writes $work/vol_RES_FORMAT/vol.df3 (+ vol.inc), sets vox_s.
voxelize() {
  local dir=$work/vol_$1_$2
  mkdir -p "$dir"
  local t0; t0=$(now)
  "$hfvox" voxelize "$model_file" -o "$dir/vol.df3" --res "$1" --bbox "$bbox" --format "$2" --range "$range" \
    --threads 2 --quiet || { echo "run.sh: hfvox voxelize $model_file --res $1 --format $2 failed" >&2; exit 1; }
  vox_s=$(elapsed "$t0" "$(now)")
  vox_time[$1_$2]=$vox_s
}

# pov_render IMAGE SCENE DIR [options]: renders IMAGE from SCENE in DIR (POV-Ray looks for files
# in the current folder first), sets render_s (trace) and parse_s.
pov_render() {
  local image=$1 scene_file=$2 dir=$3; shift 3
  local log=${image%.png}.log
  (cd "$dir" && "$povray" +I"$scene_file" +O"$image" +W"$w" +H"$h" -D -P +WT2 +L"$dir" +L"$here" File_Gamma=1.0 "$@") \
    >"$log" 2>&1 || { tail -n 20 "$log" >&2; echo "run.sh: render of $model ($*) failed" >&2; exit 1; }
  render_s=$(tr '\r' '\n' <"$log" | sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' | tail -n 1)
  parse_s=$(tr '\r' '\n' <"$log" | sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' | tail -n 1)
  [[ -n $render_s && -n $parse_s ]] || { echo "run.sh: no Trace or Parse Time in $log" >&2; exit 1; }
}

# render RES FORMAT INTERP CROSSING [options]: renders $work/img_..png, sets render_s and img.
render() {
  img=$work/img_$1_$2_$3_$4.png
  pov_render "$img" "$scene" "$work/vol_$1_$2" Declare=Acc_Interpolate="$3" Declare=Acc_Crossing="$4" "${@:5}"
}

# direct NAME TOLERANCE [options]: the function itself, $work/NAME.png; sets img, direct_s.
direct() {
  img=$work/$1.png
  mkdir -p "$work/direct"
  pov_render "$img" "$scene" "$work/direct" Declare=Acc_Direct=1 Declare=Acc_Tolerance="$2" "${@:3}"
  direct_s=$(awk -v p="$parse_s" -v t="$render_s" 'BEGIN { printf "%.3f", p + t }')
}

# The settings of one model: "RES FORMAT INTERP CROSSING" lines (sweeps A, B, C).
settings() {
  local r f i c
  for r in "${resolutions[@]}"; do
    for c in "${crossings[@]}"; do echo "$r df3-float 2 $c"; done
    for i in "${interps[@]}"; do [[ $i == 2 ]] || echo "$r df3-float $i 0"; done
    for f in "${formats[@]}"; do [[ $f == df3-float ]] || echo "$r $f 2 0"; done
  done
}

# closeup: the steam's top through a 4x zoom, at each resolution (df3-float, interpolate 2,
# exact) and from the function, against the function at a tight tolerance.
closeup() {
  local res tiles=() ref
  direct closeup_tight 1e-7 Declare=Acc_Closeup=1
  ref=$img
  echo "source,differing_share,max_displacement_px" >"$work/closeup.csv"
  for res in "${closeup_resolutions[@]}"; do
    render "$res" df3-float 2 0 Declare=Acc_Closeup=1
    mv "$img" "$work/closeup_$res.png"
    read -r share disp _ < <("$level_error" "$levels" "$work/closeup_$res.png" "$ref")
    echo "$res^3,$share,$disp" >>"$work/closeup.csv"
    tiles+=("$work/closeup_$res.png")
  done
  direct closeup_direct 1e-4 Declare=Acc_Closeup=1
  read -r share disp _ < <("$level_error" "$levels" "$img" "$ref")
  echo "function,$share,$disp" >>"$work/closeup.csv"
  tiles+=("$img")
  oiiotool "${tiles[@]}" --mosaic:pad=4 "${#tiles[@]}x1" -o "$work/closeup.png"
  mv "$work/closeup.csv" "$out/${name}_closeup.csv"
  mv "$work/closeup.png" "$out/${name}_closeup.png"
}

# thin_shell: thin_shell.hf's level 0.5, a shell 0.004 units thick, from the function and from
# volumes of it, against its closed form (a disc of radius 0.602 through the orthographic view).
thin_shell() {
  local res tiles=() dir t0 vox n off
  model=thin_shell scene=$here/shell_accuracy.pov w=$cone_size h=$cone_size
  local shell_csv=$work/shell.csv
  echo "source,voxelize_s,render_s,differing_share,differing_off_border" >"$shell_csv"
  direct shell_direct 1e-4
  read -r off n < <("$level_error" 1 "$img" --cone-borders 0.398)
  echo "function,-,$direct_s,$(awk -v n="$n" -v p=$((w * h)) 'BEGIN { print n / p }'),$off" >>"$shell_csv"
  tiles+=("$img")
  for res in "${shell_resolutions[@]}"; do
    dir=$work/shell_$res
    mkdir -p "$dir"
    t0=$(now)
    "$hfvox" voxelize "$here/thin_shell.hf" -o "$dir/vol.df3" --res "$res" --bbox -1,-1,-1,1,1,1 --field f \
      --format df3-float --threads 2 --quiet || { echo "run.sh: hfvox voxelize thin_shell.hf --res $res failed" >&2; exit 1; }
    vox=$(elapsed "$t0" "$(now)")
    pov_render "$work/shell_$res.png" "$scene" "$dir" Declare=Acc_Direct=0
    read -r off n < <("$level_error" 1 "$work/shell_$res.png" --cone-borders 0.398)
    echo "$res^3,$vox,$render_s,$(awk -v n="$n" -v p=$((w * h)) 'BEGIN { print n / p }'),$off" >>"$shell_csv"
    tiles+=("$work/shell_$res.png")
    rm -rf "$dir"
  done
  oiiotool "${tiles[@]}" --mosaic:pad=4 "${#tiles[@]}x1" -o "$work/shell.png"
  echo "thin shell (level 0.004 units thick), against its closed form:"
  awk -F, 'NR > 1 { printf "  %-9s voxelize %7s s  render %7.3f s  %7.3f%% of the pixels differ, %d of them off the border\n", $1, $2, $3, 100 * $4, $5 }' "$shell_csv"
  mv "$shell_csv" "$out/${name}_shell.csv"
  mv "$work/shell.png" "$out/${name}_shell.png"
  echo "wrote $out/${name}_closeup.csv/.png and $out/${name}_shell.csv/.png"
}

t_start=$(now)
for model in "${models[@]}"; do
  model_setup "$model"
  declare -A vox_time=()
  ref_img=""
  if [[ $model != cone ]]; then  # the reference: the finest setting
    voxelize "$model_ref_res" df3-float
    render "$model_ref_res" df3-float 2 0
    ref_img=$work/ref_$model.png
    mv "$img" "$ref_img"
    ref_line="$model,$model_ref_res,df3-float,2,0,double,$vox_s,$render_s,0,0,-,-"
    direct "tight_$model" 1e-7  # the function's own reference
    tight_img=$img
  fi
  while read -r res fmt interp cross; do
    [[ -n ${vox_time[${res}_$fmt]:-} ]] || voxelize "$res" "$fmt"
    render "$res" "$fmt" "$interp" "$cross"
    if [[ $model == cone ]]; then
      read -r share disp disc < <("$level_error" "$levels" "$img" --cone "$thresholds")
      depth=$("$crossing_depth" "$work/vol_${res}_$fmt/vol.df3" "$interp" "$cross" "$thresholds")
    else
      read -r share disp disc < <("$level_error" "$levels" "$img" "$ref_img")
      depth=-
    fi
    [[ -n ${share:-} && -n ${disp:-} ]] || { echo "run.sh: no error measure for $model $res $fmt $interp $cross" >&2; exit 1; }
    echo "$model,$res,$fmt,$interp,$cross,double,${vox_time[${res}_$fmt]},$render_s,$share,$disp,$disc,$depth" >>"$tmpcsv"
    rm -f "$img"
  done < <(settings)
  # the function itself, at the default value tolerance
  direct "direct_$model" 1e-4
  if [[ $model == cone ]]; then
    read -r share disp disc < <("$level_error" "$levels" "$img" --cone "$thresholds")
    depth=$("$crossing_depth" "$here/cone.hf" 1e-4 0 "$thresholds")
  else
    read -r share disp disc < <("$level_error" "$levels" "$img" "$tight_img")
    depth=-
  fi
  [[ -n ${share:-} && -n ${disp:-} ]] || { echo "run.sh: no error measure for $model drawn directly" >&2; exit 1; }
  echo "$model,-,function,-,0,double,-,$direct_s,$share,$disp,$disc,$depth" >>"$tmpcsv"
  [[ $model == steam ]] && closeup
  # the reference row last, unless the sweep already measured that setting
  if [[ -n $ref_img ]] && ! grep -q "^$model,$model_ref_res,df3-float,2,0," "$tmpcsv"; then echo "$ref_line" >>"$tmpcsv"; fi
  rm -rf "$work"/vol_* "$work"/ref_*
  unset vox_time
done
total_s=$(elapsed "$t_start" "$(now)")

# The table (stdout).
awk -F, -v total="$total_s" 'NR == 1 {
    printf "%-9s %5s %-9s %3s %-11s %-9s %9s %9s %9s %9s %9s %9s\n", "model", "res", "format", "int", "crossing",
      "precision", "voxel_s", "render_s", "differ_%", "disp_px", "disc_px", "depth_vox"; next }
  { c = $5 == 0 ? "exact" : "sampled " $5
    if ($3 == "function") c = "on f itself"
    printf "%-9s %5s %-9s %3s %-11s %-9s %9s %9.3f %9.3f %9.2f %9s %9s\n", $1, $2, $3, $4, c, $6, $7, $8, 100 * $9, $10, $11, $12 }
  END { printf "(precision: hfvox evaluates in double only, no float batches; %d settings in %.0f s; the function: parse + trace time)\n", NR - 1, total }' "$tmpcsv"

# The plot: error against time, one curve per method, Pareto front (lowest error for its time).
plotdata=$work/plot
mkdir -p "$plotdata"
for model in "${models[@]}"; do
  model_setup "$model"
  # a share of 0 (no pixel differs) is drawn at half a pixel's share, the log axis' floor
  floor=$(awk -v n=$((w * h)) 'BEGIN { print 50 / n }')
  awk -F, -v m="$model" -v dir="$plotdata" -v floor="$floor" 'NR > 1 && $1 == m && $9 != "-" && ($9 > 0 || m == "cone" || $3 == "function") {
      t = $7 + $8; e = 100 * $9; if (e < floor) e = floor
      if ($3 == "function") key = "function"
      else if ($3 == "df3-float" && $4 == 2) key = $5 == 0 ? "exact" : "sampled" $5
      else if ($3 == "df3-float") key = "exact_interp" $4
      else key = "exact_" $3
      printf "%d %.6f %.6f\n", $2, t, e > (dir "/" m "_" key ".dat")
      print t, e > (dir "/" m "_all.dat") }' "$tmpcsv"
  sort -g "$plotdata/${model}_all.dat" | awk 'NR == 1 || $2 < best { print; best = $2 }' >"$plotdata/${model}_pareto.dat"
done
{
  echo "set terminal pngcairo size $((${#models[@]} * 560)),520 font ',10'"
  echo "set output '$work/$name.png'"
  echo "set multiplot layout 1,${#models[@]}"
  echo "set logscale xy; set grid; set key top right font ',8'"
  echo "set xlabel 'voxelize + render time (s, 2 threads)'; set ylabel 'pixels whose level differs (%)'"
  for model in "${models[@]}"; do
    model_setup "$model"
    ref=$([[ $model == cone ]] && echo "closed form" || echo "finest setting")
    echo "set title \"$model: error against the $ref\\n(points along a curve: resolution $(IFS=,; echo "${resolutions[*]}"); 0 drawn at half a pixel)\""
    plots=()
    for f in "$plotdata/${model}"_*.dat; do
      key=$(basename "$f" .dat); key=${key#"${model}_"}
      [[ $key == all || $key == pareto ]] && continue
      label=${key/sampled/sampled }; label=${label/exact_interp/exact, interpolate }; label=${label/exact_df3/exact, df3}
      [[ $key == exact || $key == sampled* ]] && label="$label (float, interp 2)"
      if [[ $key == function ]]; then
        plots+=("'$f' using 2:3 with points pt 7 ps 2 lc rgb 'red' title 'the function itself (hyperfun, no voxels)'")
        continue
      fi
      plots+=("'$f' using 2:3 with linespoints title '$label'")
    done
    plots+=("'$plotdata/${model}_pareto.dat' using 1:2 with steps lw 3 lc rgb 'black' dt 2 title 'Pareto front'")
    plots+=("'$plotdata/${model}_pareto.dat' using 1:2 with points pt 6 ps 2.5 lc rgb 'black' notitle")
    (IFS=,; echo "plot ${plots[*]}")
  done
  echo "unset multiplot"
} >"$work/plot.gp"
gnuplot "$work/plot.gp" || { echo "run.sh: gnuplot failed ($work/plot.gp)" >&2; exit 1; }
mv "$tmpcsv" "$csv"
mv "$work/$name.png" "$out/$name.png"
echo "wrote $csv and $out/$name.png"
thin_shell

# Smooth level borders (issue 15), a table of their own: border error and trace time at one ray
# per pixel, edges smooth against edges hard and against hard borders supersampled by +A at
# 2x2, 3x3 and 4x4, on the cone (bench/render/smooth_edges_cost.sh). Not in --quick.
if ((!quick)); then
  edges_dir=$work/edges
  bash "$repo/bench/render/smooth_edges_cost.sh" "$povray" "$build/volumes" "$build/tests/bin/make_volume" \
    "$build/tests/bin/cone_border_error" 3 "$edges_dir" || true  # it exits 1 when a bar is missed
  [[ -s $edges_dir/smooth_edges.csv ]] || { echo "run.sh: the smooth-edges sweep wrote no table" >&2; exit 1; }
  mv "$edges_dir/smooth_edges.csv" "$out/${name}_edges.csv"
  echo "wrote $out/${name}_edges.csv"
fi
