// tests/bad: npr_threshold auto with more levels than a media can have.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { auto 33 }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
