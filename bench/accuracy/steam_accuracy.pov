// Accuracy benchmark, steam model (scenes/steam_threshold.pov's levels and view): level k drawn
// in grey k/5 over a blue background, so the level image is recoverable from the PNG (render
// with File_Gamma=1.0). The volume is vol.df3 with the vol.inc that hfvox wrote beside it
// (+L that folder). Declare Acc_Interpolate (0, 1, 2; default 2) and Acc_Crossing (0 exact,
// N > 0: crossing sampled N; default 0) on the command line. Acc_Direct=1 draws the model
// itself (`hyperfun "steam.hf"`, no volume) with Acc_Tolerance (default 1e-4) as its value
// tolerance; Acc_Closeup=1 looks at the plume's top through a 4x zoom.
#version 3.7;
#ifndef (Acc_Interpolate) #declare Acc_Interpolate = 2; #end
#ifndef (Acc_Crossing) #declare Acc_Crossing = 0; #end
#ifndef (Acc_Direct) #declare Acc_Direct = 0; #end
#ifndef (Acc_Tolerance) #declare Acc_Tolerance = 1e-4; #end
#ifndef (Acc_Closeup) #declare Acc_Closeup = 0; #end
#if (!Acc_Direct) #include "vol.inc" #end
#if (Acc_Closeup)
  // steam_camera.inc's camera, 4x narrower, on the top of the plume (the box ends at y = 8)
  camera { location <0, 6.3, -36> look_at <0, 6.3, 0> angle 2 * degrees(atan(tan(radians(16)) / 4)) }
#else
  #include "steam_camera.inc"
#end

global_settings { assumed_gamma 1.0 }
background { rgb <0, 0, 1> }

#declare Acc_Media = media {
  npr_threshold {
    [0.05 rgb 1/5]
    [0.15 rgb 2/5]
    [0.30 rgb 3/5]
    [0.45 rgb 4/5]
    [0.60 rgb 1]
    #if (Acc_Crossing > 0) crossing sampled Acc_Crossing #else crossing exact #end
  }
  #if (Acc_Direct)
    // the volumes' mapping: s[1] 0..0.25 onto densities 0..1 (hfvox voxelize --range 0,0.25)
    density { hyperfun "steam.hf" range 0, 0.25 bbox -8, 8 tolerance Acc_Tolerance }
  #else
    density { density_file df3 vol_File interpolate Acc_Interpolate }
  #end
}

#if (Acc_Direct)
  box { -8, 8 texture { pigment { rgbt 1 } } interior { media { Acc_Media } } hollow }
#else
  box { 0, 1 texture { pigment { rgbt 1 } } interior { media { Acc_Media } } hollow transform vol_Transform }
#end
