#!/usr/bin/env bash
# The camera turn of scenes/steam_turn.pov (clock 0..1, angle 360 * clock) at 80x60, 9 frames.
#   camera_turn.sh first_last|frame_k cartoon|strokes|lit   (lit: the lit cartoon, light fixed)
source "$(dirname "$0")/lib.sh"
check=$1 style=$2
strokes=0; [ "$style" = strokes ] && strokes=1
lit=0; [ "$style" = lit ] && lit=1
make_steam
frames=9
# The whole animation in one POV-Ray run, as the .ini does it (frames 1..9, clock 0..1).
render anim.log "$SCENES/steam_turn.ini" +I"$SCENES/steam_turn.pov" +L. +W80 +H60 \
  +KFI1 +KFF$frames +KI0 +KF1 Declare=Steam_Turn_Strokes=$strokes Declare=Steam_Turn_Lit=$lit +Oturn.png
pictures=(turn*.png)
[ ${#pictures[@]} -eq $frames ] || fail "expected $frames frames, got ${#pictures[@]}: ${pictures[*]}"
case $check in
  first_last)
    # A full turn: the last frame (360 degrees) shows what the first (0 degrees) shows, while
    # the frames in between differ (the camera did move).
    "$IMGCMP" turn1.png turn9.png --diff-out first_last.diff.png || fail "first and last frames differ"
    if "$IMGCMP" turn1.png turn3.png >/dev/null; then fail "frame 3 equals frame 1: the camera did not turn"; fi ;;
  frame_k)
    # Frame k of F (1-based) is the single picture at clock (k-1)/(F-1): here frame 4 at 0.375.
    render single.log "$SCENES/steam_turn.pov" +L. +W80 +H60 +K0.375 Declare=Steam_Turn_Strokes=$strokes Declare=Steam_Turn_Lit=$lit +Osingle.png
    "$IMGCMP" turn4.png single.png --diff-out frame_k.diff.png || fail "frame 4 differs from the render at clock 0.375"
    if "$IMGCMP" turn5.png single.png >/dev/null; then fail "frame 5 equals the render at clock 0.375"; fi ;;
  *) fail "unknown check $check" ;;
esac
echo PASS
