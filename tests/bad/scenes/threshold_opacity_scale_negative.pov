// tests/bad: colour auto with a negative opacity_scale in npr_threshold.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2] [0.4] colour auto opacity_scale -2 }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
