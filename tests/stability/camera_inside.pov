// The camera inside the volume: the cone d = 1 - 2r (tests/tools/make_volume cone) scaled to
// [-1, 1]^3, level k (d >= Tk, T = 0.2, 0.5, 0.8) a ball of radius 1 - Tk drawn in grey k/3
// (render with File_Gamma=1.0). A perspective camera with a 90 degree square view sits at
// <0, 0, -Inside_Distance> looking at the centre; its rays start inside the container.
// Declare Inside_Distance (default 0.9) and Inside_Interpolate (default 1) on the command line.
#version 3.7;
#ifndef (Inside_Distance) #declare Inside_Distance = 0.9; #end
#ifndef (Inside_Interpolate) #declare Inside_Interpolate = 1; #end

global_settings { assumed_gamma 1.0 }
camera { perspective location <0, 0, -Inside_Distance> look_at <0, 0, 1> right x up y angle 90 }
background { rgb <0, 0, 1> }

box { 0, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_threshold {
        [0.2 rgb 1/3]
        [0.5 rgb 2/3]
        [0.8 rgb 1]
      }
      density { density_file df3 "cone.df3" interpolate Inside_Interpolate }
    }
  }
  translate -0.5 scale 2
}
