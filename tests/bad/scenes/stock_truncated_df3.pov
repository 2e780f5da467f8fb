// A bad scene for tests/bad: stock_truncated (a stock 8-bit DF3 of 8^3 cut to 300 bytes).
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 1] }
    density { density_file df3 "cut8.df3" interpolate 1 } } }
  translate -0.5 }
