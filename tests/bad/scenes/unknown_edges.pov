// tests/bad: npr_threshold edges of a kind that does not exist.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.5 rgb 1] edges soft }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
