// tests/bad: a text DF3 with a word among its samples: a parse error naming the file and the sample.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 1] }
    density { density_file df3 "garbage.df3" interpolate 1 } } }
  translate -0.5 }
