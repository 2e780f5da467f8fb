// tests/bad: npr_threshold gradual wider than the gaps of the thresholds auto chooses (refused once they are chosen, naming the block).
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { auto 5 gradual 0.5 }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
