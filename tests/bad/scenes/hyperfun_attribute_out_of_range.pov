// tests/bad: an attribute the object does not have (steam.hf has s[1..3]).
#version 3.7;
camera { location <0, 0, -30> look_at 0 }
box { -8, 8 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.1 rgb 1] }
    density { hyperfun "steam.hf" attribute 5 } } } }
