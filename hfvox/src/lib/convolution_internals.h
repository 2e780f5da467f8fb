// The parts of convolution.cpp that the inclusion functions (lib/interval/) repeat exactly:
// hfConvLineR's threshold and hfConvArc's rotation into an arc's frame. Internal to
// hfvox/src/lib.
#pragma once

namespace hfvox::lib::detail {

// hfConvLineR's threshold for kernel width s, radius R and a segment of length l: the field
// at distance R from the segment's midpoint plane.
double line_r_threshold(double s, double R, double l);

// Rotation by the angle whose cosine and sine are c and s about the unit axis (i, j, k),
// applied to v (hfConvArc turns a point by -angle into its arc's frame).
void rotate_about_axis(double i, double j, double k, double c, double s, const double* v, double* out);

}  // namespace hfvox::lib::detail
