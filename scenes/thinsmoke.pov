// Figure 13 of the thesis: thin smoke (a thin convolution curve with low-frequency turbulence)
// drawn with density threshold colours.
#version 3.7;
#include "thinsmoke.inc"
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 0 }

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.20 rgb 0.30]
        [0.40 rgb 0.50]
        [0.60 rgb 0.75]
        [0.80 rgb 1.00]
      }
      density { density_file df3 thinsmoke_File interpolate 2 }
    }
  }
  hollow
  transform thinsmoke_Transform
}
