// The hyperfun pattern's values at points, through transformations, written to values.txt by
// the parser (hyperfun_values.sh compares them with hfvox eval): per line the point P in the
// scene, the model point Q = P through the inverse of the pattern's transformation, then the
// values of F (s[1], with parameters), G (s[2] over the range -1..1), H (the field f), and of
// smoke4d.hf at time 0.3 (S) and at the clock (C), and the clock as POV-Ray holds it (a single-precision
// float: +K0.7 is 0.699999988).
#version 3.7;
#include "transforms.inc"
#declare Tr = transform { scale <2, 1.5, 0.5> rotate <10, 30, -20> translate <1, -0.5, 0.25> }
#declare F = function { pattern { hyperfun "wave_ball.hf" attribute 1 parameters <0.3, 2> transform Tr } }
#declare G = function { pattern { hyperfun "wave_ball.hf" attribute 2 parameters <0.3, 2> range -1, 1 transform Tr } }
#declare H = function { pattern { hyperfun "wave_ball.hf" field transform Tr } }
#declare S = function { pattern { hyperfun "smoke4d.hf" time 0.3 } }
#declare C = function { pattern { hyperfun "smoke4d.hf" } }
#fopen Out "values.txt" write
#for (I, 0, 59)
  #declare P = <-3 + 0.1 * I, 3 * sin(I), 1.5 * cos(2 * I)>;
  #declare Q = vinv_transform(P, Tr);
  #write (Out, vstr(3, P, " ", 0, 17), " ", vstr(3, Q, " ", 0, 17), " ",
          str(F(P.x, P.y, P.z), 0, 17), " ", str(G(P.x, P.y, P.z), 0, 17), " ", str(H(P.x, P.y, P.z), 0, 17), " ",
          str(S(P.x, P.y, P.z), 0, 17), " ", str(C(P.x, P.y, P.z), 0, 17), " ", str(clock, 0, 17), "\n")
#end
#fclose Out
camera { location -5 look_at 0 }
