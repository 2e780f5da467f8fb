#!/usr/bin/env bash
# Time-varying volumes: `density_file df3 "P_%04d.df3" frames F [time T] [interpolate_time on|off]`
# (patch 0005) on key volumes of models/smoke4d.hf made by hfvox at test size.
#   time_series.sh halfway|at_keys|nearest|one_key|smoke_rise
source "$(dirname "$0")/lib.sh"
check=$1
keys() {  # keys N: smoke_0000.df3 ... at times 0..1 and smoke.inc
  "$HFVOX" voxelize "$MODELS/smoke4d.hf" -o smoke.df3 --res 40 --bbox -8,-8,-8,8,8,8 --frames "$1" \
    --time-range 0,1 --format df3-float --range 0,0.5 --quiet
}
# scene NAME 'DENSITY_FILE_ARGUMENTS': a probe of the volume, drawn twice side by side in one
# picture: as the cartoon (npr_threshold levels) and as a continuous emitting media, so both an
# exact level map and smooth densities are compared.
scene() {
  cat >"$1.pov" <<POV
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -30> look_at 0 right 34 * x up 17 * y }
background { rgb 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.05 rgb 0.3] [0.2 rgb 0.5] [0.4 rgb 0.75] [0.6 rgb 1] }
    density { density_file df3 $2 interpolate 1 } } }
  scale 16 translate <-16.5, -8, -8> }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media { emission 0.6 absorption 0.3
    density { density_file df3 $2 interpolate 1 } } }
  scale 16 translate <0.5, -8, -8> }
POV
  render "$1.log" +I"$1.pov" +L. +W120 +H60 +O"$1.png"
}
same() { "$IMGCMP" "$1.png" "$2.png" --max-diff "${3:-0}" --diff-out "$1-$2.diff.png" || fail "$4"; }
differ() { if "$IMGCMP" "$1.png" "$2.png" >/dev/null; then fail "$3"; fi; }

case $check in
  halfway)
    # Halfway between keys A (time 0) and B (time 1) the series is (A + B) / 2.
    keys 2
    "$DF3_AVERAGE" smoke_0000.df3 smoke_0001.df3 average.df3
    scene series '"smoke_%04d.df3" frames 2 time 0.5'
    scene average '"average.df3"'
    same series average 0.0040 "the series at time 0.5 differs from (A + B) / 2 by more than 1/255"
    scene a '"smoke_0000.df3"'
    scene b '"smoke_0001.df3"'
    differ series a "the series at 0.5 renders as key A: no blend"
    differ series b "the series at 0.5 renders as key B: no blend" ;;
  at_keys)
    # Key i of F sits at time i/(F-1): at those times the series is the key itself.
    keys 3
    scene series_0 '"smoke_%04d.df3" frames 3 time 0'
    scene series_half '"smoke_%04d.df3" frames 3 time 0.5'
    scene series_1 '"smoke_%04d.df3" frames 3 time 1'
    scene beyond '"smoke_%04d.df3" frames 3 time 1.7'
    for k in 0 1 2; do scene key$k "\"smoke_000$k.df3\""; done
    same series_0 key0 0 "the series at time 0 is not key 0"
    same series_half key1 0 "the series at time 0.5 is not key 1 of 3"
    same series_1 key2 0 "the series at time 1 is not key 2"
    same beyond key2 0 "a time after the last key is not clamped to the last key"
    differ key0 key2 "keys 0 and 2 render alike: the model does not change in time" ;;
  nearest)
    # interpolate_time off: the nearest key; on: a blend that is neither key.
    keys 2
    scene off_04 '"smoke_%04d.df3" frames 2 time 0.4 interpolate_time off'
    scene off_06 '"smoke_%04d.df3" frames 2 time 0.6 interpolate_time off'
    scene on_04 '"smoke_%04d.df3" frames 2 time 0.4 interpolate_time on'
    scene key0 '"smoke_0000.df3"'
    scene key1 '"smoke_0001.df3"'
    same off_04 key0 0 "interpolate_time off at 0.4 is not key 0"
    same off_06 key1 0 "interpolate_time off at 0.6 is not key 1"
    differ on_04 key0 "interpolate_time on at 0.4 renders as key 0"
    differ on_04 key1 "interpolate_time on at 0.4 renders as key 1" ;;
  one_key)
    # A series of one key volume is that volume at every time and clock.
    keys 2
    mv smoke_0001.df3 one_0000.df3
    scene single '"one_0000.df3"'
    scene t0 '"one_%04d.df3" frames 1 time 0'
    scene t05 '"one_%04d.df3" frames 1 time 0.5'
    scene t1 '"one_%04d.df3" frames 1 time 1'
    scene clock '"one_%04d.df3" frames 1'
    render clock_07.log +Iclock.pov +L. +W120 +H60 +K0.7 +Oclock_07.png
    for s in t0 t05 t1 clock clock_07; do same $s single 0 "the one-key series at $s differs from its volume"; done ;;
  smoke_rise)
    # scenes/smoke_rise.ini with hfvox's smoke.inc (smoke_File_Pattern, smoke_Frames): 5 frames
    # over 3 keys; each frame differs from the last (the plume rises), frame 3 (clock 0.5) is
    # key 1 exactly, and the stroke variant renders too.
    keys 3
    render anim.log "$SCENES/smoke_rise.ini" +I"$SCENES/smoke_rise.pov" +L. +W80 +H60 +KFI1 +KFF5 +Orise.png
    for k in 1 2 3 4 5; do [ -s rise$k.png ] || fail "frame $k was not rendered"; done
    for k in 1 2 3 4; do differ rise$k rise$((k + 1)) "frames $k and $((k + 1)) are equal"; done
    render key1.log "$SCENES/smoke_rise.pov" +L. +W80 +H60 +K0.5 Declare=Smoke_Interpolate_Time=0 +Okey1.png
    same rise3 key1 0 "frame 3 (clock 0.5) is not key 1"
    render strokes.log "$SCENES/smoke_rise.pov" +L. +W80 +H60 +K0.3 Declare=Smoke_Strokes=1 +Ostrokes.png ;;
  *) fail "unknown check $check" ;;
esac
echo PASS
