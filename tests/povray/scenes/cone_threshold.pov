// An analytic check of npr_threshold: the volume (tests/tools/make_volume cone) has density
// d = 1 - 2r around the centre of its unit cube, scaled here to [-1, 1]^3, so level k (d >= Tk)
// is a ball of radius 1 - Tk and an orthographic camera sees discs of that radius.
// Declare Cone_File (default "cone.df3"), Cone_Interpolate (default 1) and Cone_Crossing
// (0 exact, N > 0: sampled N) on the command line. Cone_Vdb=1 reads cone.vdb instead, an
// OpenVDB grid of the same samples over [-1, 1]^3 (world coordinates: no transform);
// Cone_Direct=1 draws bench/accuracy/cone.hf (+L that folder) as a hyperfun density instead.
// Cone_Edges=1 draws the level borders smooth; Cone_Gradual=W ramps the levels over W.
#version 3.7;
#ifndef (Cone_Vdb) #declare Cone_Vdb = 0; #end
#ifndef (Cone_File) #if (Cone_Vdb) #declare Cone_File = "cone.vdb"; #else #declare Cone_File = "cone.df3"; #end #end
#ifndef (Cone_Interpolate) #declare Cone_Interpolate = 1; #end
#ifndef (Cone_Crossing) #declare Cone_Crossing = 0; #end
#ifndef (Cone_Lights) #declare Cone_Lights = 0; #end
#ifndef (Cone_Scattering) #declare Cone_Scattering = 0; #end
#ifndef (Cone_Direct) #declare Cone_Direct = 0; #end
#ifndef (Cone_Edges) #declare Cone_Edges = 0; #end
#ifndef (Cone_Gradual) #declare Cone_Gradual = 0; #end

camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb <0, 0, 0.5> }
#for (I, 1, Cone_Lights)
  light_source { <-10 + I, 10, -10> rgb 1 }
#end

box { #if (Cone_Vdb) -1, 1 #else 0, 1 #end
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      #if (Cone_Scattering)  // an npr media ignores what it does not show
        emission 0.5 absorption 0.2 scattering { 1, 0.5 } intervals 10 samples 5, 5
      #end
      npr_threshold {
        [0.2 rgb 0.25]
        [0.5 rgb 0.5]
        [0.8 rgb 1.0]
        #if (Cone_Crossing > 0) crossing sampled Cone_Crossing #else crossing exact #end
        #if (Cone_Edges) edges smooth #end
        #if (Cone_Gradual > 0) gradual Cone_Gradual #end
      }
      #if (Cone_Direct)  // the same field as a HyperFun model, drawn without voxels
        density { hyperfun "cone.hf" field bbox 0, 1 }
      #else
        density {
          #if (Cone_Vdb) density_file vdb Cone_File #else density_file df3 Cone_File #end
          interpolate Cone_Interpolate
        }
      #end
    }
  }
  #if (!Cone_Vdb) translate -0.5 scale 2 #end
}
