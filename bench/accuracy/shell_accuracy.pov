// Accuracy study, the thin shell (bench/accuracy/thin_shell.hf): its level 0.5, a shell 0.004
// model units thick around the sphere of radius 0.6, seen through an orthographic camera 2.4
// units across, so every ray within 0.602 of the centre crosses it: in closed form the level is
// a disc of that radius (level_error --cone 0.398). Level 1 in white over a blue background.
// Acc_Direct=1 (default) draws the model itself; Acc_Direct=0 the volume vol.df3 that
//   hfvox voxelize thin_shell.hf -o vol.df3 --res N --bbox -1,-1,-1,1,1,1 --format df3-float
// made of it, looked up with interpolate Acc_Interpolate (default 2).
#version 3.7;
#ifndef (Acc_Direct) #declare Acc_Direct = 1; #end
#ifndef (Acc_Interpolate) #declare Acc_Interpolate = 2; #end

global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 0, -5> look_at <0, 0, 0> right x * 2.4 up y * 2.4 }
background { rgb <0, 0, 1> }

box { -1, 1
  pigment { rgbt 1 }
  hollow
  interior {
    media {
      npr_threshold { [0.5 rgb 1] crossing exact }
      #if (Acc_Direct)
        density { hyperfun "thin_shell.hf" bbox -1, 1 }
      #else
        // the volume's unit cube onto the box -1..1
        density { density_file df3 "vol.df3" interpolate Acc_Interpolate translate -0.5 scale 2 }
      #end
    }
  }
}
