// tests/bad: a hyperfun model with a syntax error (named with its line and column).
#version 3.7;
camera { location <0, 0, -30> look_at 0 }
box { -8, 8 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.1 rgb 1] }
    density { hyperfun "unclosed_parenthesis.hf" bbox -8, 8 } } } }
