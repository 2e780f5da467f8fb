#!/usr/bin/env bash
# The hyperfun pattern's values equal hfvox eval's at the same model points: through the
# pattern's transformations (scale, rotate, translate), with parameters, for an attribute, a
# range and the field, and for a 4-D model at a given time and, by default, at the clock (0.7).
#   hyperfun_values.sh POVRAY HFVOX SCENES MODELS OUT
set -euo pipefail
povray=$1 hfvox=$2 scenes=$3 models=$4 out=$5
mkdir -p "$out"; cd "$out"
rm -f values.txt
"$povray" +I"$scenes/values.pov" +L"$scenes" +W8 +H8 -D -P -F +K0.7 >render.log 2>&1 || { tail -20 render.log; exit 1; }
[ "$(wc -l <values.txt)" -eq 60 ] || { echo "FAIL: values.txt has $(wc -l <values.txt) lines, expected 60"; exit 1; }
# hfvox: f s1 s2 of wave_ball.hf at Q (a = 0.3, 2), f s1 of smoke4d.hf at (P, 0.3) and at
# (P, clock)
awk '{ print $4, $5, $6 }' values.txt | "$hfvox" eval "$scenes/wave_ball.hf" --param 0.3,2 >ball.txt
awk '{ print $1, $2, $3, 0.3 }' values.txt | "$hfvox" eval "$models/smoke4d.hf" >smoke.txt
awk '{ print $1, $2, $3, $12 }' values.txt | "$hfvox" eval "$models/smoke4d.hf" >clock.txt
paste -d' ' values.txt ball.txt smoke.txt clock.txt | awk '
  function clamp(v) { return v < 0 ? 0 : (v > 1 ? 1 : v) }
  function check(name, got, want) {
    d = got - want; if (d < 0) d = -d
    if (d > 1e-12) { printf "FAIL line %d: %s = %.17g, hfvox gives %.17g\n", NR, name, got, want; bad = 1 }
  }
  { f = $13; s1 = $14; s2 = $15; sf = $16; ss = $17; cf = $18; cs = $19
    check("F (s[1])", $7, f >= 0 ? clamp(s1) : 0)
    # the range maps the attribute, 0 outside the object included (as hfvox voxelize --range)
    check("G (s[2], range -1..1)", $8, clamp(((f >= 0 ? s2 : 0) + 1) / 2))
    check("H (f)", $9, clamp(f))
    check("S (smoke4d at time 0.3)", $10, sf >= 0 ? clamp(ss) : 0)
    check("C (smoke4d at the clock)", $11, cf >= 0 ? clamp(cs) : 0)
    if ($10 == $11) same++
    if ($7 > 0 && $7 < 1) inner++ }
  END {
    if (inner < 10) { print "FAIL: only " inner " points with an s[1] strictly between 0 and 1"; exit 1 }
    if (same > NR / 2) { print "FAIL: at clock 0.7 the default time gave the values of time 0.3 at " same " points"; exit 1 }
    if (bad) exit 1
    printf "PASS: %d points, %d of them inside the ball with 0 < s[1] < 1\n", NR, inner }'
