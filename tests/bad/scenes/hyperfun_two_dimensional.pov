// tests/bad: a 2-D object as a density.
#version 3.7;
camera { location <0, 0, -30> look_at 0 }
box { -8, 8 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.1 rgb 1] }
    density { hyperfun "two_dimensional.hf" } } } }
