# The .inc puts the volume where it was modelled: a ball at (3, -2, 5) in an uneven box,
# voxelized to a stock DF3 and rendered by stock POV-Ray through ball.inc alone, appears at the
# ball centre's projection, seen along z and along x (orthographic, 10 pixels per unit).
source "$(dirname "$0")/lib.sh"
: "${POVRAY:?}" "${VOLUME_CHECK:?}"
for fmt in df3-8 df3-16; do
  "$HFVOX" voxelize "$CASES/sphere_off_centre.hf" -o ball.df3 --res 32,32,48 --bbox -8,-6,-4,8,10,20 \
    --format $fmt --quiet
  render() {  # NAME LOCATION DIRECTION RIGHT UP
    cat > $1.pov <<POV
#version 3.7;
#include "ball.inc"
global_settings { assumed_gamma 1.0 }
background { rgb 0 }
camera { orthographic location $2 direction $3 right $4 up $5 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media { emission 2 density { density_file df3 ball_File interpolate 1 } } }
  transform ball_Transform }
POV
    "$POVRAY" +I$1.pov +O$1.png +W240 +H240 -D -A +FN8 File_Gamma=1.0 +L. > $1.log 2>&1 \
      || { cat $1.log; fail "stock povray failed on $1.pov"; }
  }
  # Along +z: image x = model x from -12, image y = model y down from 14.
  render front "<0, 2, -100>" "<0, 0, 1>" "<24, 0, 0>" "<0, 24, 0>"
  "$VOLUME_CHECK" centroid front.png --expect 150,160 --tol 1.0
  # Along -x: image x = model z from -4.
  render side "<100, 2, 8>" "<-1, 0, 0>" "<0, 0, 24>" "<0, 24, 0>"
  "$VOLUME_CHECK" centroid side.png --expect 90,160 --tol 1.0
done
echo PASS
