// tests/bad: npr_threshold gradual below 0.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 0.5] [0.5 rgb 1] gradual -0.1 }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
