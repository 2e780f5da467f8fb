// Figure 12b of the thesis drawn from the function itself: scenes/steam_threshold.pov's five
// levels and view, with the steam model (models/steam.hf) as a hyperfun density instead of a
// 200^3 volume. No voxelizing: POV-Ray compiles the model at parse time and finds each ray's
// crossings on the function.
//
//   povray scenes/steam_direct.pov +W320 +H240
#version 3.7;
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 0 }

box { -8, 8
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.05 rgb 0.25]
        [0.15 rgb 0.45]
        [0.30 rgb 0.65]
        [0.45 rgb 0.85]
        [0.60 rgb 1.00]
        crossing exact
      }
      // s[1] 0..0.25 onto densities 0..1, as the volumes of steam_threshold.pov are made
      density { hyperfun "steam.hf" attribute 1 range 0, 0.25 bbox -8, 8 }
    }
  }
  hollow
}
