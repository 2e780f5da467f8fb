// Space transformations. Each maps the point array xt in place by the inverse of the
// transformation (so hfShift3D(xt, 1, 0, 0) moves the object by +1 along x) and returns 1, as
// the original library does. Where the original divides by a parameter that may be zero, we
// leave xt unchanged and raise a model error.
#include <cmath>

#include "lib/common.h"
#include "lib/functions.h"

namespace hfvox::lib::fn {

using namespace detail;

// hfScale3D(xt, sx, sy, sz): xt /= s, per axis.
double scale3d(const ArrayRef* args, int, CallContext& ctx) {
  double* xt = array_inout(args, 0);
  const double sx = scalar(args, 1), sy = scalar(args, 2), sz = scalar(args, 3);
  if (!(std::fabs(sx) >= kEps && std::fabs(sy) >= kEps && std::fabs(sz) >= kEps)) {
    ctx.raise(ErrorKind::Model, "hfScale3D: a scale factor is zero (|s| < 1e-6)");
    return 1.0;
  }
  xt[0] /= sx;
  xt[1] /= sy;
  xt[2] /= sz;
  return 1.0;
}

// hfShift3D(xt, dx, dy, dz): xt -= d.
double shift3d(const ArrayRef* args, int, CallContext&) {
  double* xt = array_inout(args, 0);
  xt[0] -= scalar(args, 1);
  xt[1] -= scalar(args, 2);
  xt[2] -= scalar(args, 3);
  return 1.0;
}

namespace {

// Rotates the coordinates (p, q) of xt by -theta: p' = p cos + q sin, q' = -p sin + q cos.
inline void rotate_pair(double* xt, int p, int q, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double a = xt[p] * c + xt[q] * s;
  const double b = -xt[p] * s + xt[q] * c;
  xt[p] = a;
  xt[q] = b;
}

}  // namespace

// hfRotate3DX(xt, theta): rotation about x (y' = y cos + z sin, z' = -y sin + z cos).
double rotate3d_x(const ArrayRef* args, int, CallContext&) {
  rotate_pair(array_inout(args, 0), 1, 2, scalar(args, 1));
  return 1.0;
}
// hfRotate3DY(xt, theta): z' = z cos + x sin, x' = -z sin + x cos.
double rotate3d_y(const ArrayRef* args, int, CallContext&) {
  rotate_pair(array_inout(args, 0), 2, 0, scalar(args, 1));
  return 1.0;
}
// hfRotate3DZ(xt, theta): x' = x cos + y sin, y' = -x sin + y cos.
double rotate3d_z(const ArrayRef* args, int, CallContext&) {
  rotate_pair(array_inout(args, 0), 0, 1, scalar(args, 1));
  return 1.0;
}

namespace {

// Twist about `axis`: the angle goes linearly from theta1 at c1 to theta2 at c2 (extrapolated
// beyond), and the other two coordinates (p, q) are rotated by it.
double twist(const ArrayRef* args, CallContext& ctx, int axis, int p, int q, const char* what) {
  double* xt = array_inout(args, 0);
  const double c1 = scalar(args, 1), c2 = scalar(args, 2);
  const double th1 = scalar(args, 3), th2 = scalar(args, 4);
  if (c2 == c1) {
    ctx.raise(ErrorKind::Model, what);
    return 1.0;
  }
  const double t = (xt[axis] - c1) / (c2 - c1);
  rotate_pair(xt, p, q, (1.0 - t) * th1 + t * th2);
  return 1.0;
}

}  // namespace

// hfTwistX/Y/Z(xt, c1, c2, theta1, theta2).
double twist_x(const ArrayRef* args, int, CallContext& ctx) {
  return twist(args, ctx, 0, 1, 2, "hfTwistX: x1 equals x2");
}
double twist_y(const ArrayRef* args, int, CallContext& ctx) {
  return twist(args, ctx, 1, 2, 0, "hfTwistY: y1 equals y2");
}
double twist_z(const ArrayRef* args, int, CallContext& ctx) {
  return twist(args, ctx, 2, 0, 1, "hfTwistZ: z1 equals z2");
}

// hfStretch3D(xt, x0, sx, sy, sz): xt = x0 + (xt - x0) / s, per axis.
double stretch3d(const ArrayRef* args, int, CallContext& ctx) {
  double* xt = array_inout(args, 0);
  const double* x0 = array(args, 1);
  const double s[3] = {scalar(args, 2), scalar(args, 3), scalar(args, 4)};
  if (!(std::fabs(s[0]) >= kEps && std::fabs(s[1]) >= kEps && std::fabs(s[2]) >= kEps)) {
    ctx.raise(ErrorKind::Model, "hfStretch3D: a scale factor is zero (|s| < 1e-6)");
    return 1.0;
  }
  for (int i = 0; i < 3; ++i) xt[i] = x0[i] + (xt[i] - x0[i]) / s[i];
  return 1.0;
}

namespace {

// Taper along `axis`: the scale goes linearly from s1 at c1 to s2 at c2 and is constant outside;
// the other two coordinates are divided by it. A scale below EPS is taken as 1 (the original's
// rule).
double taper(const ArrayRef* args, CallContext& ctx, int axis, int p, int q, const char* what) {
  double* xt = array_inout(args, 0);
  const double c1 = scalar(args, 1), c2 = scalar(args, 2);
  const double s1 = scalar(args, 3), s2 = scalar(args, 4);
  double scale;
  if (xt[axis] < c1) {
    scale = s1;
  } else if (xt[axis] > c2) {
    scale = s2;
  } else if (c2 == c1) {
    ctx.raise(ErrorKind::Model, what);
    return 1.0;
  } else {
    const double t = (xt[axis] - c1) / (c2 - c1);
    scale = (1.0 - t) * s1 + t * s2;
  }
  if (std::fabs(scale) < kEps) scale = 1.0;
  xt[p] /= scale;
  xt[q] /= scale;
  return 1.0;
}

}  // namespace

// hfTaperX/Y/Z(xt, c1, c2, s1, s2).
double taper_x(const ArrayRef* args, int, CallContext& ctx) {
  return taper(args, ctx, 0, 1, 2, "hfTaperX: x1 equals x2");
}
double taper_y(const ArrayRef* args, int, CallContext& ctx) {
  return taper(args, ctx, 1, 2, 0, "hfTaperY: y1 equals y2");
}
double taper_z(const ArrayRef* args, int, CallContext& ctx) {
  return taper(args, ctx, 2, 0, 1, "hfTaperZ: z1 equals z2");
}

namespace {

// Space mapping by potential functions: for each source/target pair (3 values each), the
// point moves by -w * (target - source), w the potential of its distance to the target in
// units of b_i (1 + |target_i - source_i|) per axis. `cubic` selects the compactly supported
// potential (1 - r)^3 / (1 + r) for r <= 1; else exp(-r^2).
double space_map(const ArrayRef* args, CallContext& ctx, bool cubic) {
  double* xt = array_inout(args, 0);
  const double* from = array(args, 1);
  const double* to = array(args, 2);
  const double* b = array(args, 3);
  const int n = size(args, 1);
  for (int i = 0; i + 2 < n; i += 3) {
    double dt[3], u[3];
    for (int k = 0; k < 3; ++k) {
      dt[k] = to[i + k] - from[i + k];
      const double scale = b[i + k] * (1.0 + std::fabs(dt[k]));
      if (scale == 0.0) {
        ctx.raise(ErrorKind::Model, cubic ? "hfSpaceMapCubic: an influence parameter b is zero"
                                          : "hfSpaceMapExp: an influence parameter b is zero");
        return 1.0;
      }
      u[k] = (xt[k] - to[i + k]) / scale;
    }
    const double r2 = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
    double w;
    if (cubic) {
      const double r = std::sqrt(r2);
      if (!(r <= 1.0)) continue;
      w = (1.0 - r) * (1.0 - r) * (1.0 - r) / (1.0 + r);
    } else {
      w = std::exp(-r2);
    }
    for (int k = 0; k < 3; ++k) xt[k] -= w * dt[k];
  }
  return 1.0;
}

}  // namespace

// hfSpaceMapCubic(xt, source, target, b) and hfSpaceMapExp(xt, source, target, b).
double space_map_cubic(const ArrayRef* args, int, CallContext& ctx) { return space_map(args, ctx, true); }
double space_map_exp(const ArrayRef* args, int, CallContext& ctx) { return space_map(args, ctx, false); }

}  // namespace hfvox::lib::fn
