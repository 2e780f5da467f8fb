// Lit cartoon levels on analytic balls (tests/povray/lit_spheres.sh checks the pictures against
// their closed form with tests/tools/lit_check). The volume (tests/tools/make_volume balls:...)
// has density max(0, 1 - |p - c| / R) around each ball, its unit cube scaled here to [-1, 1]^3,
// so level T of a ball is a sphere of radius R (1 - T); an orthographic camera looks along +z,
// one parallel light shines from direction <Lit_LX, Lit_LY, Lit_LZ>.
// Declare on the command line: Lit_File ("balls.df3"), Lit_Function (1: density { spherical },
// a unit ball at the origin, instead of the file), Lit_On (0: no lit block, the plain cartoon),
// Lit_Tones (2), Lit_Shadows (cast_shadows, 0), Lit_Casts (npr_casts_shadow, 0), Lit_Wall (1:
// a white wall at z = 1.5 behind the balls), Lit_LX, Lit_LY, Lit_LZ (-1, 1, -1).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#ifndef (Lit_File) #declare Lit_File = "balls.df3"; #end
#ifndef (Lit_Function) #declare Lit_Function = 0; #end
#ifndef (Lit_On) #declare Lit_On = 1; #end
#ifndef (Lit_Tones) #declare Lit_Tones = 2; #end
#ifndef (Lit_Shadows) #declare Lit_Shadows = 0; #end
#ifndef (Lit_Casts) #declare Lit_Casts = 0; #end
#ifndef (Lit_Wall) #declare Lit_Wall = 0; #end
#ifndef (Lit_LX) #declare Lit_LX = -1; #end
#ifndef (Lit_LY) #declare Lit_LY = 1; #end
#ifndef (Lit_LZ) #declare Lit_LZ = -1; #end

camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb <0, 0, 0.5> }
light_source { 100 * <Lit_LX, Lit_LY, Lit_LZ> rgb 1 parallel point_at <0, 0, 0> }
#if (Lit_Wall)
  plane { -z, -1.5 pigment { rgb 1 } finish { ambient 0.2 diffuse 0.8 } }
#end

box { 0, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_threshold {   // lit_spheres.sh passes the same levels to lit_check
        [0.2 rgb 0.3 #if (Lit_On) shadow rgb 0.1 #end]
        [0.5 rgb 0.6 #if (Lit_On) shadow rgb 0.4 #end]
        [0.8 rgb 0.9 #if (Lit_On) shadow rgb 0.7 #end]
        #if (Lit_On)
          lit { tones Lit_Tones light 1 cast_shadows Lit_Shadows }
        #end
      }
      #if (Lit_Casts) npr_casts_shadow on #end
      #if (Lit_Function)
        density { spherical scale 0.5 translate 0.5 }  // radius 1 at the origin once the box is placed
      #else
        density { density_file df3 Lit_File interpolate 2 }
      #end
    }
  }
  translate -0.5 scale 2
}
