#!/usr/bin/env bash
# Lit cartoon levels (npr_threshold lit { }) on analytic balls, against their closed form
# (tests/tools/lit_check: tones from N . L of the sphere's normal, cast shadows of one ball on
# another and on a wall). Scene: scenes/lit_spheres.pov, 256x256 (a power of two: POV-Ray's
# orthographic rays through the pixel centres of columns c and W - 1 - c mirror exactly).
#
#   lit_spheres.sh POVRAY MAKE_VOLUME LIT_CHECK IMGCMP SCENES OUT CASE
# CASE: tones2 | tones4 | function | shadow | wall | one_tone | mirror | threads | shadow_rays
set -euo pipefail
povray=$1 make_volume=$2 lit_check=$3 imgcmp=$4 scenes=$5 out=$6 case=$7
mkdir -p "$out"; cd "$out"
size=256
# The scene's levels (T, lit grey, shadow grey), as lit_spheres.pov declares them.
levels=(--level 0.2,0.3,0.1 --level 0.5,0.6,0.4 --level 0.8,0.9,0.7)
one_ball="0,0,0,1"
# Ball B sits 1 unit from ball A towards the light <-1, 1, -0.3>: it shadows A's upper left.
two_balls="0.2,-0.2,0.2,0.75;-0.4917,0.4917,-0.0075,0.3"

volume() { "$make_volume" "balls:$1" balls.df3 64 float; }
render() {  # render OUT.png [Declare=...]
  local png=$1; shift
  "$povray" +Iscenes/lit_spheres.pov +O"$png" +W$size +H$size -D -P +FN8 File_Gamma=1.0 "$@" \
    >"${png%.png}.log" 2>&1 || { tail -20 "${png%.png}.log"; exit 1; }
}
balls_args() { local IFS=';'; for b in $1; do printf -- '--ball\n%s\n' "$b"; done; }
check() {  # check PNG BALLS [lit_check options]
  local png=$1 balls=$2; shift 2
  mapfile -t b < <(balls_args "$balls")
  "$lit_check" "$png" "${b[@]}" "${levels[@]}" "$@"
}
mkdir -p scenes; cp "$scenes/lit_spheres.pov" scenes/

case $case in
  tones2|tones4)
    tones=${case#tones}
    volume "$one_ball"
    render lit.png Declare=Lit_Tones=$tones
    check lit.png "$one_ball" --light -1,1,-1 --tones "$tones" --require-tones ;;
  function)  # density { spherical }: normals by central differences of POV-Ray's density
    render lit.png Declare=Lit_Function=1 Declare=Lit_Tones=3
    check lit.png "$one_ball" --light -1,1,-1 --tones 3 --require-tones ;;
  shadow)  # ball B between the light and ball A: A's shadow outline is B's level sphere seen along L
    volume "$two_balls"
    render lit.png Declare=Lit_Shadows=1 Declare=Lit_LX=-1 Declare=Lit_LY=1 Declare=Lit_LZ=-0.3
    check lit.png "$two_balls" --light -1,1,-0.3 --tones 2 --shadows --require-cast-shadow 300 ;;
  wall)  # npr_casts_shadow: the wall behind gets level 1's flat shadow; without it, none
    volume "$one_ball"
    wall_lit=$(awk 'BEGIN { printf "%.6f", 0.2 + 0.8 / sqrt(3) }')  # ambient + diffuse N . L, N = -z
    render casts.png Declare=Lit_On=0 Declare=Lit_Wall=1 Declare=Lit_Casts=1
    check casts.png "$one_ball" --tones 1 --light -1,1,-1 --wall 1.5,$wall_lit,0.2 --casts --require-cast-shadow 2000
    render plain.png Declare=Lit_On=0 Declare=Lit_Wall=1
    check plain.png "$one_ball" --tones 1 --light -1,1,-1 --wall 1.5,$wall_lit,0.2 ;;
  one_tone)  # tones 1 is the cartoon without lit, pixel for pixel (cast shadows asked for or not)
    volume "$one_ball"
    render unlit.png Declare=Lit_On=0
    render one.png Declare=Lit_Tones=1 Declare=Lit_Shadows=1
    "$imgcmp" unlit.png one.png --diff-out diff.png ;;
  mirror)  # the light mirrored in x gives the picture mirrored in x
    volume "$one_ball"
    render left.png Declare=Lit_Tones=3 Declare=Lit_LX=-1
    render right.png Declare=Lit_Tones=3 Declare=Lit_LX=1
    check left.png "$one_ball" --light -1,1,-1 --tones 3 --mirror-of right.png ;;
  threads)  # cast shadows, anti-aliasing: the same picture with 1 and 2 threads
    volume "$two_balls"
    common=(Declare=Lit_Shadows=1 Declare=Lit_LX=-1 Declare=Lit_LY=1 Declare=Lit_LZ=-0.3 +A0.1)
    render one_thread.png "${common[@]}" +WT1
    render two_threads.png "${common[@]}" +WT2
    "$imgcmp" one_thread.png two_threads.png --diff-out diff.png ;;
  shadow_rays)  # only what is asked: POV-Ray counts no shadow ray without cast_shadows (it prints
    # "Shadow Ray Tests" only when there was one), with or without lit, and some with it
    volume "$one_ball"
    render unlit.png Declare=Lit_On=0
    render lit.png Declare=Lit_Tones=2
    render shadows.png Declare=Lit_Tones=2 Declare=Lit_Shadows=1
    for log in unlit.log lit.log; do
      if grep -H "Shadow Ray Tests" "$log"; then echo "FAIL: $log: shadow rays without cast_shadows"; exit 1; fi
    done
    grep -H "Shadow Ray Tests" shadows.log || { echo "FAIL: no shadow ray with cast_shadows on"; exit 1; }
    echo PASS ;;
  *) echo "lit_spheres.sh: unknown case $case" >&2; exit 2 ;;
esac
