// The steam cartoon of steam_threshold.pov lit by one light: each of the five levels shows a lit
// tone and a shadow tone (npr_threshold's lit { }, docs/lit-cartoon.md).
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float
//   povray +L<folder of steam.inc> scenes/steam_lit.pov +W320 +H240
//
// Declare on the command line:
//   Steam_Light_Side  -1: the light is on the left (default), 1: on the right
//   Steam_Tones       tones per level (2)
//   Steam_Cast_Shadows 1: the plume shadows itself (cast_shadows on)
//   Steam_Gooch       1: tones tinted from cool (shadow) to warm (lit)
//   Steam_Ground      1: a ground below the plume, seen from a little higher, receives the
//                     plume's cartoon shadow (npr_casts_shadow on)
#version 3.7;
#include "steam.inc"        // steam_File, steam_Transform (written by hfvox)

#ifndef (Steam_Light_Side) #declare Steam_Light_Side = -1; #end
#ifndef (Steam_Tones) #declare Steam_Tones = 2; #end
#ifndef (Steam_Cast_Shadows) #declare Steam_Cast_Shadows = 0; #end
#ifndef (Steam_Gooch) #declare Steam_Gooch = 0; #end
#ifndef (Steam_Ground) #declare Steam_Ground = 0; #end

#if (Steam_Ground)
  camera { location <0, 9, -40> look_at <0, -1, 0> angle 34 }
#else
  #include "steam_camera.inc"
#end

global_settings { assumed_gamma 1.0 }
background { rgb <0.55, 0.62, 0.72> }
// Upper left (or right), a little in front of the plume.
light_source { <60 * Steam_Light_Side, 40, -30> rgb 1 }

#if (Steam_Ground)
  plane { y, -8 pigment { rgb <0.85, 0.8, 0.7> } finish { ambient 0.35 diffuse 0.65 } }
#end

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_threshold {
        [0.05 rgb 0.40 shadow rgb 0.22]
        [0.15 rgb 0.55 shadow rgb 0.32]
        [0.30 rgb 0.70 shadow rgb 0.42]
        [0.45 rgb 0.85 shadow rgb 0.52]
        [0.60 rgb 1.00 shadow rgb 0.62]
        crossing exact
        lit {
          tones Steam_Tones
          light 1
          cast_shadows Steam_Cast_Shadows
          #if (Steam_Gooch) gooch warm rgb <1, 0.9, 0.7> cool rgb <0.55, 0.65, 1> #end
        }
      }
      #if (Steam_Ground) npr_casts_shadow on #end
      density { density_file df3 steam_File interpolate 2 }
    }
  }
  hollow
  transform steam_Transform
}
