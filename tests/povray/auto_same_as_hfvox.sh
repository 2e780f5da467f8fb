#!/usr/bin/env bash
# The thresholds POV-Ray chooses for `auto N method M` on a density file are the numbers
# `hfvox info FILE --levels N --method M` prints (one code in npr), so a user can copy them.
#   auto_same_as_hfvox.sh POVRAY HFVOX MAKE_VOLUME SCENES OUT METHOD N
# (POV-Ray wraps its messages at 80 columns by inserting a newline: removing the newlines
# gives the message back.)
set -euo pipefail
povray=$1 hfvox=$2 make_volume=$3 scenes=$4 out=$5 method=$6 n=$7
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 64 stock16
methods="volume otsu"; index=0
for m in $methods; do [ "$m" = "$method" ] && break; index=$((index + 1)); done
"$povray" +I"$scenes/cone_levels.pov" +Ocone.png +W16 +H16 -D -P +FN8 Declare=Cone_Auto="$n" \
  Declare=Cone_Method=$index >render.log 2>&1 || { tail -20 render.log; exit 1; }
"$hfvox" info cone.df3 --levels "$n" --method "$method" >info.txt
pov=$(tr -d '\n' <render.log | grep -o "auto $n method $method: [^)]*samples)") || { echo "FAIL: POV-Ray printed no thresholds"; tail render.log; exit 1; }
info=$(grep -o "auto $n method $method: .*samples)" info.txt) || { echo "FAIL: hfvox info printed no thresholds"; cat info.txt; exit 1; }
echo "povray:     $pov"
echo "hfvox info: $info"
[ "$pov" = "$info" ] || { echo "FAIL: they differ"; exit 1; }
echo PASS
