// A bad scene for tests/bad: stock_huge_df3 (a stock DF3 header claiming 65535^3 samples).
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 1] }
    density { density_file df3 "huge8.df3" interpolate 1 } } }
  translate -0.5 }
