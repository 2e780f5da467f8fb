#!/usr/bin/env bash
# Two renders of one scene with different options must give identical pictures.
#   same_picture.sh POVRAY MAKE_VOLUME IMGCMP SCENE OUT "OPTIONS A" "OPTIONS B"
set -euo pipefail
povray=$1 make_volume=$2 imgcmp=$3 scene=$4 out=$5 a=$6 b=$7
mkdir -p "$out"; cd "$out"
"$make_volume" cone cone.df3 48 float
# shellcheck disable=SC2086
"$povray" +I"$scene" +Oa.png +W160 +H160 -D -P +FN8 $a >a.log 2>&1 || { tail -20 a.log; exit 1; }
# shellcheck disable=SC2086
"$povray" +I"$scene" +Ob.png +W160 +H160 -D -P +FN8 $b >b.log 2>&1 || { tail -20 b.log; exit 1; }
"$imgcmp" a.png b.png --diff-out diff.png
