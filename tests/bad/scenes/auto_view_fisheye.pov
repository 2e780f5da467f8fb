// tests/bad: npr_threshold auto method view with a camera it cannot trace.
#version 3.7;
camera { fisheye location <0, 0, -3> look_at 0 angle 180 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { auto 3 method view }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
