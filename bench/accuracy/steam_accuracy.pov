// Accuracy benchmark, steam model (scenes/steam_threshold.pov's levels and view): level k drawn
// in grey k/5 over a blue background, so the level image is recoverable from the PNG (render
// with File_Gamma=1.0). The volume is vol.df3 with the vol.inc that hfvox wrote beside it
// (+L that folder). Declare Acc_Interpolate (0, 1, 2; default 2) and Acc_Crossing (0 exact,
// N > 0: crossing sampled N; default 0) on the command line.
#version 3.7;
#ifndef (Acc_Interpolate) #declare Acc_Interpolate = 2; #end
#ifndef (Acc_Crossing) #declare Acc_Crossing = 0; #end
#include "vol.inc"
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb <0, 0, 1> }

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.05 rgb 1/5]
        [0.15 rgb 2/5]
        [0.30 rgb 3/5]
        [0.45 rgb 4/5]
        [0.60 rgb 1]
        #if (Acc_Crossing > 0) crossing sampled Acc_Crossing #else crossing exact #end
      }
      density { density_file df3 vol_File interpolate Acc_Interpolate }
    }
  }
  hollow
  transform vol_Transform
}
