// The steam of Figure 12c drawn with each stroke style of npr_strokes (the gallery of
// docs/strokes-gallery.md). Steam_Style picks one (default 0):
//   0 plain   1 taper   2 jitter   3 pencil   4 ink   5 chalk   6 image brush (brushes/bristle.png)
//
//   hfvox voxelize models/steam.hf -o steam.df3 --res 200 --bbox -8,-8,-8,8,8,8 --format df3-float --range 0,0.25
//   povray +L<folder of steam.inc> scenes/steam_brushes.pov Declare=Steam_Style=3 +W640 +H480
#version 3.7;
#include "steam.inc"
#include "steam_camera.inc"

global_settings { assumed_gamma 1.0 }
background { rgb 1 }

#ifndef (Steam_Style) #declare Steam_Style = 0; #end
// The image brush shows its bristles only a few pixels wide: its strokes are drawn twice as wide.
#declare W = (Steam_Style = 6 ? 2 : 1);

box { 0, 1
  texture { pigment { rgbt 1 } }
  interior {
    media {
      npr_strokes {
        [0.05 rgb 0.05 width 1.5 * W]
        [0.20 rgb 0.20 width 2 * W]
        [0.40 rgb 0.30 width 2.5 * W]
        [0.60 rgb 0.40 width 3 * W]
        spacing 6
        keep 0.6
        seed 1
        #switch (Steam_Style)
          #case (1) taper 0.8 #break
          #case (2) jitter 1.5 #break
          #case (3) brush pencil #break
          #case (4) brush ink #break
          #case (5) brush chalk #break
          #case (6) brush "brushes/bristle.png" spacing 0.2 #break
        #end
      }
      density { density_file df3 steam_File interpolate 2 }
    }
  }
  hollow
  transform steam_Transform
}
