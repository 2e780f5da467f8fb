// npr_threshold's outline on the analytic cone volume: light bands with a black line where the
// level changes, on the circles of radius 80 and 50 pixels (at 240x240). Declare Cone_Smooth=1
// (edges smooth) and Cone_Gradual=W (gradual W): the outline stays on the borders.
#version 3.7;
#ifndef (Cone_Smooth) #declare Cone_Smooth = 0; #end
#ifndef (Cone_Gradual) #declare Cone_Gradual = 0; #end
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb 1 }
box { 0, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_threshold {
        [0.2 rgb 0.9]
        [0.5 rgb 0.8]
        outline rgb 0 width 2
        #if (Cone_Smooth) edges smooth #end
        #if (Cone_Gradual > 0) gradual Cone_Gradual #end
      }
      density { density_file df3 "cone.df3" interpolate 1 }
    }
  }
  translate -0.5 scale 2
}
