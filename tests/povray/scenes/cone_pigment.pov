// The density_file pattern as a pigment, for comparing lookups pixel by pixel: the slice z = Z
// of the cone volume (tests/tools/make_volume cone) over [-0.9, 0.9]^2 (two voxels of 48
// inside the faces: there a DF3 holds its edge samples while a grid fades to its background),
// grey = density, seen through the pattern's own lookup (no crossing finder). Cone_Vdb=1 reads
// cone.vdb, an OpenVDB grid of the same samples over [-1, 1]^3, instead of cone.df3.
#version 3.7;
#ifndef (Cone_Vdb) #declare Cone_Vdb = 0; #end
#ifndef (Cone_Interpolate) #declare Cone_Interpolate = 1; #end
#ifndef (Cone_Z) #declare Cone_Z = 0.1; #end

camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 1.8 up y * 1.8 }
plane { z, Cone_Z
  pigment {
    #if (Cone_Vdb) density_file vdb "cone.vdb" #else density_file df3 "cone.df3" #end
    interpolate Cone_Interpolate
    #if (!Cone_Vdb) translate -0.5 scale 2 #end
  }
  finish { ambient 1 diffuse 0 }
}
