// The steam cartoon of steam_threshold.pov (Figure 12b) drawn from an OpenVDB grid: the same
// levels, the same view, the density read sparse with `density_file vdb` and looked up in the
// grid's world coordinates, so the container is simply the box the grid was made in.
//
//   hfvox voxelize models/steam.hf -o steam.vdb --res 200 --bbox -8,-8,-8,8,8,8 --format vdb --range 0,0.25
//   povray +L<folder of steam.inc> scenes/steam_vdb.pov +W320 +H240
// Declare=Steam_Edges_Smooth=1 and Declare=Steam_Gradual=W as in steam_threshold.pov.
#version 3.7;
#ifndef (Steam_Edges_Smooth) #declare Steam_Edges_Smooth = 0; #end
#ifndef (Steam_Gradual) #declare Steam_Gradual = 0; #end
#include "steam.inc"        // steam_File, steam_Grid, steam_Min, steam_Max (written by hfvox)
#ifndef (steam_Grid)
  #error "steam.inc describes a DF3 file: write the volume with hfvox voxelize --format vdb (or render steam_threshold.pov)"
#end
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 0 }

box { steam_Min, steam_Max
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.05 rgb 0.25]
        [0.15 rgb 0.45]
        [0.30 rgb 0.65]
        [0.45 rgb 0.85]
        [0.60 rgb 1.00]
        crossing exact
        #if (Steam_Edges_Smooth) edges smooth #end
        #if (Steam_Gradual > 0) gradual Steam_Gradual #end
      }
      density { density_file vdb steam_File grid steam_Grid interpolate 2 }
    }
  }
  hollow
}
