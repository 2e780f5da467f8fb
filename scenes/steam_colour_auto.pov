// `colour auto`: the steam in front of a wall, red on the left and blue on the right. Each
// level takes the smoke's own colour (white) laid over what lies behind it with opacity
// 1 - exp(-A T): strokes are pink over red and pale blue over blue, as the smoke would be.
//   Steam_Auto  1 (default): strokes of colour auto; 0: the same strokes in a fixed dark grey
//   Steam_Bands 1: also npr_threshold bands of colour auto under the strokes (default 0)
//   Steam_Wall_Only 1: the wall alone, without the steam (for the tests)
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25
//   povray +L<folder of steam.inc> scenes/steam_colour_auto.pov +W640 +H480
#version 3.7;
#include "steam.inc"
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 1 }

#ifndef (Steam_Auto) #declare Steam_Auto = 1; #end
#ifndef (Steam_Bands) #declare Steam_Bands = 0; #end
#ifndef (Steam_Wall_Only) #declare Steam_Wall_Only = 0; #end

// The wall, lit by nothing: its colours are exactly these.
box { <-40, -30, 12>, <0, 30, 13> pigment { rgb <0.75, 0.12, 0.10> } finish { emission 1 diffuse 0 ambient 0 } }
box { <0, -30, 12>, <40, 30, 13> pigment { rgb <0.10, 0.20, 0.75> } finish { emission 1 diffuse 0 ambient 0 } }

#if (!Steam_Wall_Only)
box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_strokes {
        #if (Steam_Auto)
          [0.05 width 2]
          [0.20 width 2]
          [0.40 width 3]
          [0.60 width 3]
          colour auto
          smoke_colour rgb 1
          opacity_scale 3
        #else
          [0.05 rgb 0.1 width 2]
          [0.20 rgb 0.1 width 2]
          [0.40 rgb 0.1 width 3]
          [0.60 rgb 0.1 width 3]
        #end
        spacing 6
        keep 0.6
        seed 1
      }
      #if (Steam_Bands)
      npr_threshold {
        [0.05] [0.20] [0.40] [0.60]
        colour auto
        smoke_colour rgb 1
        opacity_scale 1
      }
      #end
      density { density_file df3 steam_File interpolate 2 }
    }
  }
  hollow
  transform steam_Transform
}
#end
