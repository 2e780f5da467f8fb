// npr_threshold's outline on the analytic cone volume: light bands with a black line where the
// level changes, on the circles of radius 80 and 50 pixels (at 240x240).
#version 3.7;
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
      }
      density { density_file df3 "cone.df3" interpolate 1 }
    }
  }
  translate -0.5 scale 2
}
