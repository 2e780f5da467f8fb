// The hyperfun pattern as an ordinary pattern: a stock emitting media with a density map and a
// pigment with a colour map, both on the cone field d = max(0, 1 - 2r) of bench/accuracy/cone.hf.
// Stock_Hyperfun=1 takes the field from the model (+L bench/accuracy), 0 from the same formula
// as a POV-Ray function: the two pictures must be the same.
#version 3.7;
#ifndef (Stock_Hyperfun) #declare Stock_Hyperfun = 1; #end
#declare Cone = function { max(0, 1 - 2 * sqrt((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5) + (z - 0.5) * (z - 0.5))) }
#macro Field()
  #if (Stock_Hyperfun) hyperfun "cone.hf" field bbox 0, 1 #else function { Cone(x, y, z) } #end
#end

camera { location <0.5, 0.5, -2> look_at <0.5, 0.5, 0.5> angle 40 }
background { rgb 0 }
plane { z, 1.2
  pigment { Field() color_map { [0 rgb <0, 0, 0.3>] [0.4 rgb <0.2, 0.6, 0.2>] [0.8 rgb <1, 1, 0>] } scale 1.8 translate <-0.4, -0.4, 0> }
  finish { ambient 1 diffuse 0 }
}
box { 0, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      emission 2
      method 3 intervals 5 samples 3, 3
      density { Field() density_map { [0 rgb 0] [0.3 rgb <0.1, 0.2, 0.5>] [1 rgb <1, 0.6, 0.2>] } }
    }
  }
}
