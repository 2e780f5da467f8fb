// npr_strokes with every stroke style at once on the analytic cone volume (see cone_strokes.pov):
// a pencil outer level with jitter, an ink level with taper, a chalk level, and the bristle
// image brush; each level its own look, for the thread-count test.
#version 3.7;
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb 1 }
box { 0, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_strokes {
        [0.2 rgb 0 width 2 brush pencil jitter 1.5]
        [0.4 rgb 0 width 2 brush ink taper 0.6]
        [0.6 rgb 0 width 3 brush chalk]
        [0.8 rgb 0 width 4 brush "brushes/bristle.png" spacing 0.3]
        spacing 6 keep 0.7 seed 3
      }
      density { density_file df3 "cone.df3" interpolate 1 }
    }
  }
  translate -0.5 scale 2
}
