// tests/bad: a tolerance of 0.
#version 3.7;
camera { location <0, 0, -30> look_at 0 }
box { -8, 8 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.1 rgb 1] }
    density { hyperfun "steam.hf" tolerance 0 } } } }
