// Figure 6 of the thesis: a cylinder with a smooth inner density (left) and with turbulence
// added (right), both drawn with density threshold colours.
//
//   hfvox voxelize models/cylinder.hf -o cylinder_smooth.df3 --res 128 --bbox -8,-8,-8,8,8,8 --format df3-float --param 0
//   hfvox voxelize models/cylinder.hf -o cylinder_turbulent.df3 --res 128 --bbox -8,-8,-8,8,8,8 --format df3-float --param 1
//   povray +L<folder of cylinder_smooth.inc> scenes/cylinder.pov +W640 +H480
#version 3.7;
#include "cylinder_smooth.inc"
#include "cylinder_turbulent.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 0 }
camera { location <0, 4, -40> look_at <0, 0, 0> angle 40 }


#macro Cylinder(File, Transform, X)
box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.10 rgb 0.30]
        [0.35 rgb 0.55]
        [0.60 rgb 0.80]
        [0.80 rgb 1.00]
      }
      density { density_file df3 File interpolate 1 }
    }
  }
  hollow
  transform Transform
  translate x * X
}
#end

Cylinder(cylinder_smooth_File, cylinder_smooth_Transform, -9)
Cylinder(cylinder_turbulent_File, cylinder_turbulent_Transform, 9)
