// Accuracy benchmark, thin smoke model (scenes/thinsmoke.pov's levels and view): level k drawn
// in grey k/4 over a blue background, so the level image is recoverable from the PNG (render
// with File_Gamma=1.0). The volume is vol.df3 with the vol.inc that hfvox wrote beside it
// (+L that folder). Declare Acc_Interpolate (0, 1, 2; default 2) and Acc_Crossing (0 exact,
// N > 0: crossing sampled N; default 0) on the command line. Acc_Direct=1 draws the model
// itself (`hyperfun "thinsmoke.hf"`, no volume) with Acc_Tolerance (default 1e-4) as its value
// tolerance.
#version 3.7;
#ifndef (Acc_Interpolate) #declare Acc_Interpolate = 2; #end
#ifndef (Acc_Crossing) #declare Acc_Crossing = 0; #end
#ifndef (Acc_Direct) #declare Acc_Direct = 0; #end
#ifndef (Acc_Tolerance) #declare Acc_Tolerance = 1e-4; #end
#if (!Acc_Direct) #include "vol.inc" #end
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb <0, 0, 1> }

#declare Acc_Media = media {
  npr_threshold {
    [0.02 rgb 1/4]
    [0.08 rgb 2/4]
    [0.16 rgb 3/4]
    [0.26 rgb 1]
    #if (Acc_Crossing > 0) crossing sampled Acc_Crossing #else crossing exact #end
  }
  #if (Acc_Direct)
    // the volumes' mapping: s[1] 0..0.3 onto densities 0..1 (hfvox voxelize --range 0,0.3)
    density { hyperfun "thinsmoke.hf" range 0, 0.3 bbox -8, 8 tolerance Acc_Tolerance }
  #else
    density { density_file df3 vol_File interpolate Acc_Interpolate }
  #end
}

#if (Acc_Direct)
  box { -8, 8 texture { pigment { rgbt 1 } } interior { media { Acc_Media } } hollow }
#else
  box { 0, 1 texture { pigment { rgbt 1 } } interior { media { Acc_Media } } hollow transform vol_Transform }
#end
