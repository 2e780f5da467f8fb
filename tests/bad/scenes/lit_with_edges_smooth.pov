// tests/bad: a lit block with edges smooth (a lit level's tone has no single point to blend from).
#version 3.7;
camera { location <0, 0, -3> look_at 0 }
light_source { <-5, 5, -5> rgb 1 }
box { 0, 1 pigment { rgbt 1 } hollow
  interior { media {
    npr_threshold { [0.2 rgb 0.5] [0.4 rgb 1] lit { tones 2 } edges smooth }
    density { density_file df3 "vol.df3" interpolate 1 } } }
  translate -0.5 }
