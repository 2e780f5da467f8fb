// Stock parity for density files: POV-Ray's own spiral.df3 (a stock 8-bit DF3 from its include
// folder) as emitting and absorbing media, in every interpolation mode, near the faces too
// (the container is slightly larger than the unit cube, where stock wraps).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0.5, 0.6, -1.6> look_at <0.5, 0.5, 0.5> angle 50 }
background { rgb <0.1, 0.1, 0.2> }
light_source { <3, 5, -4> rgb 1 }
#macro Spiral(I, X)
box { -0.05, 1.05
  pigment { rgbt 1 } hollow
  interior { media {
    emission <1, 0.7, 0.3> absorption 0.5 intervals 4 samples 3, 3 method 3
    density { density_file df3 "spiral.df3" interpolate I }
  } }
  scale 0.3 translate x * X
}
#end
Spiral(0, 0.0)
Spiral(1, 0.35)
Spiral(2, 0.7)
