// The view of the thesis's steam images: the plume (modelled in -8..8 with its skeleton along
// +y) seen from the front. Steam_Camera_Angle (degrees about y, default 0) turns the camera
// around the plume for the animation of section 5.3.
#ifndef (Steam_Camera_Angle) #declare Steam_Camera_Angle = 0; #end
camera {
  location <0, 0.5, -36>
  look_at <0, 0.5, 0>
  angle 32
  rotate y * Steam_Camera_Angle
}
