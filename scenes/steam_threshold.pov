// Figure 12b of the thesis: the steam model drawn with density threshold colours, five levels
// from dark (thin steam) to white (dense), over a black background.
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float
//   povray +L<folder of steam.inc> scenes/steam_threshold.pov +W320 +H240
#version 3.7;
#include "steam.inc"        // steam_File, steam_Transform (written by hfvox)
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 0 }

// For the benchmarks: lights and scattering the cartoon does not show (and must not pay for).
#ifndef (Steam_Lights) #declare Steam_Lights = 0; #end
#ifndef (Steam_Scattering) #declare Steam_Scattering = 0; #end
#for (I, 1, Steam_Lights)
  light_source { <-20 + 10 * I, 30, -40> rgb 1 }
#end

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      #if (Steam_Scattering)
        emission 1 scattering { 2, 1 } intervals 20 samples 20, 20 method 3
      #end
      npr_threshold {
        [0.05 rgb 0.25]
        [0.15 rgb 0.45]
        [0.30 rgb 0.65]
        [0.45 rgb 0.85]
        [0.60 rgb 1.00]
        crossing exact
      }
      density { density_file df3 steam_File interpolate 2 }
    }
  }
  hollow
  transform steam_Transform
}
