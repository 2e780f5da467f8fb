// tests/bad: an extended DF3 cut short (damaged.df3 is made at test time): a parse error naming it.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 1] }
    density { density_file df3 "damaged.df3" interpolate 1 } } }
  translate -0.5 }
