// Accuracy benchmark, analytic volume: the cone d = 1 - 2r (bench/accuracy/cone.hf voxelized
// over the unit cube, or tests/tools/make_volume cone), scaled to [-1, 1]^3, so level k is a
// ball of radius 1 - Tk and the orthographic camera (2.4 units over the image) sees discs of
// that radius. Level k is drawn in grey k/3 over a blue background, so the level image is
// recoverable from the PNG (render with File_Gamma=1.0).
// Declare on the command line: Acc_File (default "vol.df3"), Acc_Interpolate (0, 1, 2;
// default 2) and Acc_Crossing (0 exact, N > 0: crossing sampled N; default 0); Acc_Direct=1
// draws the model itself (`hyperfun "cone.hf"`, no volume; +L bench/accuracy) instead, with
// Acc_Tolerance (default 1e-4) as its value tolerance.
#version 3.7;
#ifndef (Acc_File) #declare Acc_File = "vol.df3"; #end
#ifndef (Acc_Interpolate) #declare Acc_Interpolate = 2; #end
#ifndef (Acc_Crossing) #declare Acc_Crossing = 0; #end
#ifndef (Acc_Direct) #declare Acc_Direct = 0; #end
#ifndef (Acc_Tolerance) #declare Acc_Tolerance = 1e-4; #end

global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb <0, 0, 1> }

// The container starts 0.3 before the volume along the view (density 0 there): the rays'
// segments are then not symmetric about the plane z = 1/2 of their density maxima, so sampled
// crossings with an odd N do not find every maximum exactly by putting their middle sample on it.
box { <0, 0, -0.3>, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_threshold {
        [0.2 rgb 1/3]
        [0.5 rgb 2/3]
        [0.8 rgb 1]
        #if (Acc_Crossing > 0) crossing sampled Acc_Crossing #else crossing exact #end
      }
      #if (Acc_Direct)
        density { hyperfun "cone.hf" field bbox 0, 1 tolerance Acc_Tolerance }
      #else
        density { density_file df3 Acc_File interpolate Acc_Interpolate }
      #end
    }
  }
  translate -0.5 scale 2
}
