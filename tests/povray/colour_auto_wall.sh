#!/usr/bin/env bash
# `colour auto` over a wall half red (left), half blue (right): the steam's strokes are the
# smoke's white laid over the wall by the formula (imgsmoke), reddish on the left and bluish on
# the right. Linear 16-bit PNG (File_Gamma 1) so the pixels are the renderer's own values.
#   colour_auto_wall.sh POVRAY IMGSMOKE SCENES_DIR VOLUMES OUT
set -euo pipefail
povray=$1 imgsmoke=$2 scenes=$3 volumes=$4 out=$5
mkdir -p "$out"; cd "$out"
render() {
  "$povray" +I"$scenes/steam_colour_auto.pov" +O"$1" +W160 +H120 -D -P +FN16 File_Gamma=1.0 +L"$volumes" "${@:2}" \
    >"$1.log" 2>&1 || { tail -20 "$1.log"; exit 1; }
}
render auto.png Declare=Steam_Auto=1
render wall.png Declare=Steam_Wall_Only=1
# smoke_colour rgb 1, opacity_scale 3, densest threshold 0.60 (scenes/steam_colour_auto.pov)
"$imgsmoke" auto.png wall.png 1 1 1 3 0.60 | tee check.txt
read -r _ _ ln _ _ lr lg lb _ _ rn _ _ rr rg rb < <(sed -n 's/[:,;]/ /g; /^left half/p' check.txt)
awk -v ln="$ln" -v lr="$lr" -v lb="$lb" -v rn="$rn" -v rr="$rr" -v rb="$rb" 'BEGIN {
  if (ln < 50 || rn < 50) { print "FAIL: too few stroke pixels on a half"; exit 1 }
  if (!(lr > lb + 0.2)) { print "FAIL: the strokes over the red wall are not reddish"; exit 1 }
  if (!(rb > rr + 0.2)) { print "FAIL: the strokes over the blue wall are not bluish"; exit 1 }
  print "PASS: reddish over red, bluish over blue" }'
