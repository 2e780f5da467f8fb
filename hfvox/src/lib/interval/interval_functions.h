// Every inclusion function (library.h's IntervalFn), by file, named as its per-point function in
// lib/functions.h. inclusion_functions.cpp attaches them to the HyperFun names; nothing else
// calls them directly. Internal to hfvox/src/lib.
//
// Where an argument interval has an infinite bound (or is whole(): maybe NaN), the result and
// the in-out arrays are replaced by whole() (inclusion_functions.cpp), but the function still
// runs for the error kinds it flags: it must flag those soundly for any interval, and may
// answer anything else there.
#pragma once

#include "lib/library.h"

namespace hfvox::lib::inclusion {

#define HFVOX_LIB_INCLUSION(name) Interval name(IntervalRef* args, int nargs, IntervalContext& ctx)

// primitives.cpp
HFVOX_LIB_INCLUSION(sphere);
HFVOX_LIB_INCLUSION(ellipsoid);
HFVOX_LIB_INCLUSION(cylinder_x);
HFVOX_LIB_INCLUSION(cylinder_y);
HFVOX_LIB_INCLUSION(cylinder_z);
HFVOX_LIB_INCLUSION(ell_cyl_x);
HFVOX_LIB_INCLUSION(ell_cyl_y);
HFVOX_LIB_INCLUSION(ell_cyl_z);
HFVOX_LIB_INCLUSION(torus_x);
HFVOX_LIB_INCLUSION(torus_y);
HFVOX_LIB_INCLUSION(torus_z);
HFVOX_LIB_INCLUSION(block);
HFVOX_LIB_INCLUSION(superell);
HFVOX_LIB_INCLUSION(cone_x);
HFVOX_LIB_INCLUSION(cone_y);
HFVOX_LIB_INCLUSION(cone_z);
HFVOX_LIB_INCLUSION(ell_cone_x);
HFVOX_LIB_INCLUSION(ell_cone_y);
HFVOX_LIB_INCLUSION(ell_cone_z);
HFVOX_LIB_INCLUSION(sawtooth);

// gardner.cpp
HFVOX_LIB_INCLUSION(noise_g);
HFVOX_LIB_INCLUSION(a_noise_g);
// Gardner's series over a box (also for hfA_Crackles).
Interval gardner_series(const Interval* x, const Interval& amp, const Interval& freq, const Interval& phase);

// blobby.cpp
HFVOX_LIB_INCLUSION(blobby);
HFVOX_LIB_INCLUSION(metaball);
HFVOX_LIB_INCLUSION(soft);

// transforms.cpp
HFVOX_LIB_INCLUSION(scale3d);
HFVOX_LIB_INCLUSION(shift3d);
HFVOX_LIB_INCLUSION(rotate3d_x);
HFVOX_LIB_INCLUSION(rotate3d_y);
HFVOX_LIB_INCLUSION(rotate3d_z);
HFVOX_LIB_INCLUSION(twist_x);
HFVOX_LIB_INCLUSION(twist_y);
HFVOX_LIB_INCLUSION(twist_z);
HFVOX_LIB_INCLUSION(stretch3d);
HFVOX_LIB_INCLUSION(taper_x);
HFVOX_LIB_INCLUSION(taper_y);
HFVOX_LIB_INCLUSION(taper_z);
HFVOX_LIB_INCLUSION(space_map_cubic);
HFVOX_LIB_INCLUSION(space_map_exp);

// blends.cpp
HFVOX_LIB_INCLUSION(blend_uni);
HFVOX_LIB_INCLUSION(blend_int);

// conv_segments.cpp
HFVOX_LIB_INCLUSION(conv_line);
HFVOX_LIB_INCLUSION(conv_curve);
HFVOX_LIB_INCLUSION(conv_line_r);

// conv_point.cpp
HFVOX_LIB_INCLUSION(conv_point);

// conv_arc.cpp
HFVOX_LIB_INCLUSION(conv_arc);

// conv_triangles.cpp
HFVOX_LIB_INCLUSION(conv_triangle);
HFVOX_LIB_INCLUSION(conv_mesh);

// bezier.cpp
HFVOX_LIB_INCLUSION(bezier_volume);

// distance.cpp
HFVOX_LIB_INCLUSION(d_cone_x);
HFVOX_LIB_INCLUSION(d_cone_y);
HFVOX_LIB_INCLUSION(d_cone_z);
HFVOX_LIB_INCLUSION(d_cylinder);
HFVOX_LIB_INCLUSION(d_ellipsoid);
HFVOX_LIB_INCLUSION(d_torus_x);
HFVOX_LIB_INCLUSION(d_torus_y);
HFVOX_LIB_INCLUSION(d_torus_z);
HFVOX_LIB_INCLUSION(d_blend_uni);
HFVOX_LIB_INCLUSION(d_blend_int);

// sardf.cpp
HFVOX_LIB_INCLUSION(d_uni);
HFVOX_LIB_INCLUSION(d_int);
HFVOX_LIB_INCLUSION(d_sub);

// noise.cpp
HFVOX_LIB_INCLUSION(a_noise_p);
HFVOX_LIB_INCLUSION(a_turbulence);

// attributes.cpp
HFVOX_LIB_INCLUSION(a_wave);
HFVOX_LIB_INCLUSION(a_checker_board);
HFVOX_LIB_INCLUSION(a_union);
HFVOX_LIB_INCLUSION(a_set_color);
HFVOX_LIB_INCLUSION(a_set_attributes);
HFVOX_LIB_INCLUSION(a_lerp);
HFVOX_LIB_INCLUSION(a_clamp);
HFVOX_LIB_INCLUSION(a_floor);
HFVOX_LIB_INCLUSION(a_pulse);
HFVOX_LIB_INCLUSION(a_step);
HFVOX_LIB_INCLUSION(a_smooth_step);
HFVOX_LIB_INCLUSION(a_modulo);

// tables.cpp (look-ups into attribute tables)
HFVOX_LIB_INCLUSION(a_crackles);
HFVOX_LIB_INCLUSION(a_circles);
HFVOX_LIB_INCLUSION(a_look_up_table);
HFVOX_LIB_INCLUSION(a_smooth_look_up_table);
HFVOX_LIB_INCLUSION(a_spline);

// colour.cpp
HFVOX_LIB_INCLUSION(a_rgb_to_hsv);
HFVOX_LIB_INCLUSION(a_hsv_to_rgb);

#undef HFVOX_LIB_INCLUSION

}  // namespace hfvox::lib::inclusion
