#!/usr/bin/env bash
# frame_change on pictures with a known change: a 10x10 square moving by 5 pixels on black
# changes 100 of the 150 pixels drawn in either frame; the same picture twice changes nothing.
source "$(dirname "$0")/lib.sh"
: "${FRAME_CHANGE:?}"
oiiotool --pattern constant:color=0,0,0 40x30 3 -d uint8 -o black.png
oiiotool black.png --fill:color=0.5,0.5,0.5 10x10+5+5 -d uint8 -o a.png
oiiotool black.png --fill:color=0.5,0.5,0.5 10x10+10+5 -d uint8 -o b.png
"$FRAME_CHANGE" a.png b.png >ab.out; cat ab.out
grep -q '100 changed of 150 drawn pixels (66.67%), 8.33% of the image' ab.out || fail "a.png -> b.png"
"$FRAME_CHANGE" a.png a.png b.png b.png >aabb.out; cat aabb.out
grep -q 'mean change: 22.22% of the drawn pixels, 2.78% of the image per frame (3 pairs); largest 66.67%' aabb.out || fail "mean over 3 pairs"
# On a white background (strokes) black marks count as drawn; the tolerance decides what changed.
oiiotool --pattern constant:color=1,1,1 40x30 3 -d uint8 -o white.png
oiiotool white.png --fill:color=0.4,0.4,0.4 10x10+5+5 -d uint8 -o s1.png
oiiotool white.png --fill:color=0,0,0 10x10+5+5 -d uint8 -o s2.png
"$FRAME_CHANGE" --background 1 --tol 0.5 s1.png s2.png >s.out; cat s.out
grep -q '0 changed of 100 drawn pixels' s.out || fail "a change below the tolerance counted"
"$FRAME_CHANGE" --background 1 --tol 0.2 s1.png s2.png >s.out; cat s.out
grep -q '100 changed of 100 drawn pixels' s.out || fail "a change above the tolerance not counted"
rc=0; "$FRAME_CHANGE" a.png missing.png 2>bad.err || rc=$?
[ $rc = 2 ] && grep -q 'cannot read missing.png' bad.err || fail "a missing frame was not refused (exit $rc)"
echo PASS
