// Two plumes of steam side by side, drawn with strokes: each level's contour splits into two
// pieces on every image row, and each piece gets its own outline (no stroke across the gap).
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25
//   povray +L<folder of steam.inc> scenes/two_plumes.pov +W640 +H480
#version 3.7;
#include "steam.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 1 }
camera { location <0, 0, -34> look_at <0, 0, 0> angle 40 }

#declare Steam_Media = media {
  npr_strokes {
    [0.05 rgb 0.05 width 1]
    [0.20 rgb 0.20 width 2]
    [0.40 rgb 0.30 width 2]
    spacing 6 keep 0.6 seed 1
  }
  density { density_file df3 steam_File interpolate 1 }
}

#macro Plume(X)
box { 0, 1
  texture { pigment { rgbt 1 } }
  interior { media { Steam_Media } }
  hollow
  transform steam_Transform
  translate x * X
}
#end

Plume(-6)
Plume(6)
