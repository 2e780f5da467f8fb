// Figure 12a of the thesis: the steam model rendered realistically with stock media, with the
// media settings of its Figure 11 (emission 1, scattering {2,1}, intervals 20, samples 20,20,
// method 3, tricubic density, frequency 0). Slow on purpose: it is the baseline the cartoon
// methods are measured against.
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25
//   povray +L<folder of steam.inc> scenes/steam_realistic.pov +W320 +H240
//
// (--format df3-8 makes the thesis's 8-bit file instead: the same picture to within 1/255.)
//
// Declare=Steam_Emission_Only=1 gives the faster emission-only variant (same sampling, no
// scattering, no light).
#version 3.7;
#include "steam.inc"        // steam_File, steam_Transform (written by hfvox)
#include "steam_camera.inc" // the view shared by all steam scenes

global_settings { assumed_gamma 1.0 }
background { rgb 0 }

#ifndef (Steam_Emission_Only) #declare Steam_Emission_Only = 0; #end

#if (!Steam_Emission_Only)
light_source { <-20, 30, -40> rgb 1 }
#end

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      emission 1
      #if (!Steam_Emission_Only)
      scattering { 2, 1 }
      #end
      intervals 20 samples 20, 20 method 3
      density { density_file df3 steam_File interpolate 2 frequency 0 }
    }
  }
  hollow
  transform steam_Transform
}
