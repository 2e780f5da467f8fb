// tests/bad: a negative jitter in an entry.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_strokes { [0.2 rgb 0 width 2] [0.4 rgb 0 width 2 jitter -1] }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
