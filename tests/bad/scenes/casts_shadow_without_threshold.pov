// tests/bad: npr_casts_shadow in a media without an npr_threshold before it.
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
light_source { <-5, 5, -5> rgb 1 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_casts_shadow on
    npr_threshold { [0.2 rgb 0.5] }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
