// tests/bad: a lit block whose level takes colour auto (a lit level needs its own colour).
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
light_source { <-5, 5, -5> rgb 1 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 0.5] [0.4 colour auto] lit { tones 2 } }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
