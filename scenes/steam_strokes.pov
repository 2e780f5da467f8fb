// Figure 12c of the thesis: the steam model drawn with hand-drawn strokes along the contours of
// four density isosurfaces, 1 to 3 pixels wide from the outside in, on white paper. The deeper
// levels keep only a random part of their strokes (keep), so the outline is clear and the
// inside fuzzy.
//
// The README's docs/demo_strokes.png:
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25
//   povray +L<folder of steam.inc> scenes/steam_strokes.pov +W640 +H480 +A0.3
#version 3.7;
#include "steam.inc"
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 1 }

#ifndef (Steam_Bands) #declare Steam_Bands = 0; #end

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_strokes {
        [0.05 rgb 0.05 width 1]
        [0.20 rgb 0.20 width 2]
        [0.40 rgb 0.30 width 2]
        [0.60 rgb 0.40 width 3]
        spacing 6
        keep 0.6
        seed 1
      }
      #if (Steam_Bands)  // colour bands under the strokes
      npr_threshold {
        [0.05 rgb 0.92]
        [0.20 rgb 0.85]
        [0.40 rgb 0.78]
        [0.60 rgb 0.70]
      }
      #end
      density { density_file df3 steam_File interpolate 2 }
    }
  }
  hollow
  transform steam_Transform
}
