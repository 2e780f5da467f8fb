// hfConvPoint, hfConvLine, hfConvCurve, hfConvLineR, hfConvArc, hfConvTriangle, hfConvMesh
// against the Cauchy kernel integrated numerically, the original's closed form, and the hard
// cases of issue 8 (points on the skeleton, on a segment's extension, far away, tiny and huge
// kernel widths, nearly collinear segments, zero-length segments).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "call.h"
#include "lib/cauchy_segments.h"
#include "quadrature.h"

namespace hfvox::lib::testing {
namespace {

double conv_line(const std::vector<double>& a, const std::vector<double>& b, double s,
                 const std::vector<double>& x, double T = 0.0) {
  return Call("hfconvline").array(x).array(a).array(b).array({s}).scalar(T).run();
}

long double reference_line(const std::vector<double>& a, const std::vector<double>& b, double s,
                           const std::vector<double>& x, int pieces = 2048) {
  return segment_integral({a[0], a[1], a[2]}, {b[0], b[1], b[2]}, s, {x[0], x[1], x[2]}, pieces);
}

// The original library's closed form, as it writes it (two arctangents, |d|^2 - t^2).
double original_line_formula(const std::vector<double>& a, const std::vector<double>& b, double S,
                             const std::vector<double>& x) {
  const double ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
  const double l = std::sqrt(ex * ex + ey * ey + ez * ez);
  const double ax = ex / l, ay = ey / l, az = ez / l;
  const double dx = x[0] - a[0], dy = x[1] - a[1], dz = x[2] - a[2];
  const double xx = dx * ax + dy * ay + dz * az;
  const double p = std::sqrt(1 + S * S * (dx * dx + dy * dy + dz * dz - xx * xx));
  const double q = std::sqrt(1 + S * S * (dx * dx + dy * dy + dz * dz + l * l - 2 * l * xx));
  return xx / (2 * p * p * (p * p + S * S * xx * xx)) + (l - xx) / (2 * p * p * q * q) +
         (std::atan(S * xx / p) + std::atan(S * (l - xx) / p)) / (2 * S * p * p * p);
}

TEST(ConvLine, EqualsTheKernelIntegratedAlongTheSegment) {
  const std::vector<double> a = {0.3, -1.0, 0.5}, b = {1.7, 2.0, -0.4};
  for (double s : {0.5, 1.5, 3.0}) {
    for (const std::vector<double>& x : {std::vector<double>{0.0, 0.0, 0.0}, {2.0, 1.0, 1.0},
                                         {-1.0, 3.0, 0.2}, {1.0, 0.5, 0.05}}) {
      const double f = conv_line(a, b, s, x);
      const long double ref = reference_line(a, b, s, x);
      EXPECT_NEAR(f, static_cast<double>(ref), 1e-13 * static_cast<double>(ref)) << "s=" << s;
    }
  }
}

TEST(ConvLine, AgreesWithTheOriginalClosedFormToTenDigits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 200; ++i) {
    const std::vector<double> a = {u(rng), u(rng), u(rng)}, b = {u(rng), u(rng), u(rng)};
    const std::vector<double> x = {u(rng), u(rng), u(rng)};
    const double s = 0.2 + std::fabs(u(rng));
    const double ours = conv_line(a, b, s, x);
    const double original = original_line_formula(a, b, s, x);
    EXPECT_NEAR(ours, original, 1e-10 * std::fabs(original)) << i;
  }
}

TEST(ConvLine, SubtractsTheThreshold) {
  const std::vector<double> a = {0, 0, 0}, b = {1, 0, 0}, x = {0.5, 0.7, 0};
  EXPECT_DOUBLE_EQ(conv_line(a, b, 1.5, x, 0.25), conv_line(a, b, 1.5, x) - 0.25);
}

TEST(ConvCurve, OfAPolylineIsTheSumOfItsSegmentsIntegrals) {
  const std::vector<double> v = {0, -6, 0, 0, -5, 0, 0, -4, 0, 0, -2, 0, 0.5, 0, 0.3};
  const std::vector<double> s = {1.5, 1.0, 0.7, 2.0};
  for (const std::vector<double>& x : {std::vector<double>{0.1, -4.5, 0.2}, {1.0, -1.0, -1.0}, {0, 3, 0}}) {
    long double ref = 0;
    for (int k = 0; k < 4; ++k)
      ref += segment_integral({v[3 * k], v[3 * k + 1], v[3 * k + 2]}, {v[3 * k + 3], v[3 * k + 4], v[3 * k + 5]},
                              s[k], {x[0], x[1], x[2]});
    const double f = Call("hfconvcurve").array(x).array(v).array(s).scalar(0.1).run();
    EXPECT_NEAR(f, static_cast<double>(ref) - 0.1, 1e-13 * static_cast<double>(ref));
  }
}

TEST(ConvCurve, ThesisSteamSkeletonIsSymmetricAboutItsAxis) {
  std::vector<double> v;
  for (double y : {-6.0, -5.0, -4.0, -2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0}) v.insert(v.end(), {0.0, y, 0.0});
  const std::vector<double> s(9, 1.5);
  auto f = [&](double x, double y, double z) {
    return Call("hfconvcurve").array({x, y, z}).array(v).array(s).scalar(0.1).run();
  };
  EXPECT_DOUBLE_EQ(f(1.0, 2.5, 0.0), f(-1.0, 2.5, 0.0));
  EXPECT_NEAR(f(1.0, 2.5, 0.0), f(0.0, 2.5, 1.0), 1e-15);
  EXPECT_NEAR(f(0.6, 2.5, 0.8), f(1.0, 2.5, 0.0), 1e-15);
  EXPECT_GT(f(0, 2.5, 0), f(0.5, 2.5, 0));
  EXPECT_GT(f(0.5, 2.5, 0), f(2.0, 2.5, 0));
}

// ---- issue 8: hard cases ----

TEST(ConvCurveHardCases, OnTheSkeletonTheFieldIsFiniteAndMatchesTheIntegral) {
  const std::vector<double> v = {0, 0, 0, 2, 0, 0, 2, 3, 0};
  const std::vector<double> s = {1.5, 1.5};
  for (const std::vector<double>& x : {std::vector<double>{1, 0, 0}, {0, 0, 0}, {2, 0, 0}, {2, 1.5, 0}}) {
    const double f = Call("hfconvcurve").array(x).array(v).array(s).scalar(0.0).run();
    const long double ref = segment_integral({0, 0, 0}, {2, 0, 0}, 1.5, {x[0], x[1], x[2]}, 8192) +
                            segment_integral({2, 0, 0}, {2, 3, 0}, 1.5, {x[0], x[1], x[2]}, 8192);
    EXPECT_NEAR(f, static_cast<double>(ref), 1e-12 * static_cast<double>(ref));
  }
}

TEST(ConvCurveHardCases, OnASegmentsExtensionMatchesTheOneDimensionalIntegral) {
  // Points on the line through the segment beyond its end: the original's two arctangents
  // cancel there; the field must keep its relative accuracy.
  const std::vector<double> a = {0, 0, 0}, b = {1, 0, 0};
  for (double d : {0.5, 10.0, 1e3, 1e6}) {
    const std::vector<double> x = {1.0 + d, 0.0, 0.0};
    const double f = conv_line(a, b, 1.5, x);
    const long double ref = reference_line(a, b, 1.5, x);
    EXPECT_GT(f, 0.0);
    EXPECT_NEAR(f, static_cast<double>(ref), 1e-12 * static_cast<double>(ref)) << "d=" << d;
  }
}

TEST(ConvCurveHardCases, FarAwayAndOnTheExtensionTheFieldKeepsTwelveDigits) {
  const std::vector<double> v = {0, -6, 0, 0, -5, 0, 0, -4, 0};
  const std::vector<double> s = {1.5, 1.5};
  for (const std::vector<double>& x : {std::vector<double>{1e6, 0, 0}, {0, 1e6, 0}, {-1e6, 1e6, 3e5}}) {
    const double f = Call("hfconvcurve").array(x).array(v).array(s).scalar(0.0).run();
    const long double ref = segment_integral({0, -6, 0}, {0, -5, 0}, 1.5, {x[0], x[1], x[2]}, 8) +
                            segment_integral({0, -5, 0}, {0, -4, 0}, 1.5, {x[0], x[1], x[2]}, 8);
    ASSERT_TRUE(std::isfinite(f));
    EXPECT_GE(f, 0.0);
    EXPECT_NEAR(f, static_cast<double>(ref), 1e-12 * static_cast<double>(ref));
    const double with_threshold = Call("hfconvcurve").array(x).array(v).array(s).scalar(0.1).run();
    EXPECT_DOUBLE_EQ(with_threshold, -0.1);
  }
}

TEST(ConvCurveHardCases, HugeCoordinatesGiveTheThresholdNotNaN) {
  const std::vector<double> v = {0, 0, 0, 1, 0, 0};
  for (double c : {1e150, 1e200, 1e308, -1e308}) {
    const double f = Call("hfconvcurve").array({c, c, 0}).array(v).array({1.5}).scalar(0.1).run();
    EXPECT_DOUBLE_EQ(f, -0.1) << c;
  }
}

TEST(ConvCurveHardCases, TinyKernelWidthGivesTheSegmentLength) {
  // S -> 0: the kernel tends to 1, so the field tends to the total length.
  const std::vector<double> v = {0, 0, 0, 3, 0, 0, 3, 4, 0};
  for (double s : {1e-6, 1e-9, 0.0}) {
    const double f = Call("hfconvcurve").array({1, 1, 1}).array(v).array({s, s}).scalar(0.0).run();
    EXPECT_NEAR(f, 7.0, 7.0 * 3 * s * s * 30 + 1e-14) << "s=" << s;
  }
  const double f = Call("hfconvcurve").array({1, 1, 1}).array(v).array({1e-6, 1e-6}).scalar(0.0).run();
  const long double ref = segment_integral({0, 0, 0}, {3, 0, 0}, 1e-6, {1, 1, 1}) +
                          segment_integral({3, 0, 0}, {3, 4, 0}, 1e-6, {1, 1, 1});
  EXPECT_NEAR(f, static_cast<double>(ref), 1e-14 * 7.0);
}

TEST(ConvCurveHardCases, LargeKernelWidthIsSharpAndAccurate) {
  // S = 1e3: a tube of width ~1e-3; on the skeleton the field is about pi / (2 S).
  const std::vector<double> a = {0, 0, 0}, b = {1, 0, 0};
  const double on = conv_line(a, b, 1e3, {0.5, 0, 0});
  EXPECT_NEAR(on, 3.14159265358979 / 2e3, 1e-9);
  for (const std::vector<double>& x : {std::vector<double>{0.5, 1e-3, 0}, {0.5, 0.1, 0}, {1.0005, 0, 0}}) {
    const double f = conv_line(a, b, 1e3, x);
    const long double ref = reference_line(a, b, 1e3, x, 65536);
    EXPECT_NEAR(f, static_cast<double>(ref), 1e-10 * static_cast<double>(ref));
  }
}

TEST(ConvCurveHardCases, NearlyCollinearSegmentsJoinSmoothly) {
  // A straight segment split at its middle gives the same field; bent by 1e-9 it differs by
  // no more than the bend can explain.
  const std::vector<double> straight = {0, 0, 0, 2, 0, 0};
  const std::vector<double> split = {0, 0, 0, 1, 0, 0, 2, 0, 0};
  const std::vector<double> bent = {0, 0, 0, 1, 1e-9, 0, 2, 0, 0};
  for (const std::vector<double>& x : {std::vector<double>{1, 0, 0}, {1, 0.3, 0}, {2.5, 0.1, 0.1}, {1, 1e-9, 0}}) {
    const double f0 = Call("hfconvcurve").array(x).array(straight).array({1.5}).scalar(0).run();
    const double f1 = Call("hfconvcurve").array(x).array(split).array({1.5, 1.5}).scalar(0).run();
    const double f2 = Call("hfconvcurve").array(x).array(bent).array({1.5, 1.5}).scalar(0).run();
    EXPECT_NEAR(f1, f0, 1e-14 * f0);
    EXPECT_NEAR(f2, f0, 1e-8 * f0);
  }
}

TEST(ConvCurveHardCases, AZeroLengthSegmentIsAModelErrorNotANaN) {
  const std::vector<double> with_repeat = {0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 2, 0};
  const std::vector<double> without = {0, 0, 0, 1, 0, 0, 1, 2, 0};
  Call c("hfconvcurve");
  c.array({0.5, 0.5, 0}).array(with_repeat).array({1.5, 1.5, 1.5}).scalar(0.1);
  const double f = c.run();
  EXPECT_TRUE(c.raised());
  EXPECT_EQ(c.error_kind(), ErrorKind::Model);
  EXPECT_NE(c.error().find("zero length"), std::string::npos) << c.error();
  const double g = Call("hfconvcurve").array({0.5, 0.5, 0}).array(without).array({1.5, 1.5}).scalar(0.1).run();
  EXPECT_DOUBLE_EQ(f, g) << "the zero-length segment contributes nothing";
}

TEST(ConvCurveHardCases, VectorAndScalarKernelsAgree) {
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) GTEST_SKIP() << "no AVX2 on this CPU";
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int n : {1, 3, 4, 5, 9, 17}) {
    std::vector<double> v(3 * (n + 1)), s(n);
    for (double& c : v) c = u(rng);
    for (double& c : s) c = 0.1 + std::fabs(u(rng));
    s[0] = 0.0;  // one segment with the S = 0 limit
    for (int i = 0; i < 20; ++i) {
      const double x[3] = {u(rng), u(rng), u(rng)};
      detail::PreparedSegments segs;
      detail::prepare_segments(v.data(), v.data() + 3, s.data(), n, &segs);
      const double a = detail::cauchy_segments_scalar(segs, x);
      const double b = detail::cauchy_segments_avx2(segs, x);
      EXPECT_NEAR(a, b, 1e-14 * std::fabs(a)) << n;
    }
  }
}

TEST(ConvCurve, SkeletonsChangingBetweenCallsAreNeverMixedUp) {
  // The prepared segments are cached per thread; more skeletons than the cache holds, in turn,
  // and a skeleton edited in place, must each give their own field.
  std::vector<std::vector<double>> skeletons;
  for (int k = 0; k < 6; ++k) skeletons.push_back({0, 0, 0, 1.0 + k, 0, 0, 1.0 + k, 1, 0});
  const std::vector<double> x = {0.5, 0.5, 0.2};
  std::vector<double> expected;
  for (const auto& v : skeletons)
    expected.push_back(static_cast<double>(segment_integral({0, 0, 0}, {v[3], 0, 0}, 1.5, {x[0], x[1], x[2]}) +
                                           segment_integral({v[3], 0, 0}, {v[3], 1, 0}, 1.5, {x[0], x[1], x[2]})));
  for (int round = 0; round < 3; ++round)
    for (size_t k = 0; k < skeletons.size(); ++k) {
      const double f = Call("hfconvcurve").array(x).array(skeletons[k]).array({1.5, 1.5}).scalar(0).run();
      EXPECT_NEAR(f, expected[k], 1e-13 * expected[k]) << "skeleton " << k;
    }
  Call c("hfconvcurve");
  c.array(x).array(skeletons[0]).array({1.5, 1.5}).scalar(0);
  const double before = c.run();
  c.mutable_arg(1)[3] = 4.0;  // move the joint; same array, new values
  c.mutable_arg(1)[6] = 4.0;
  EXPECT_NE(c.run(), before);
  EXPECT_NEAR(c.run(), expected[3], 1e-13 * expected[3]);
}

TEST(ConvCurve, ThreadsEvaluatingDifferentSkeletonsGetTheirOwnResults) {
  const std::vector<double> x = {0.3, 0.2, 0.1};
  auto field = [&](double len) {
    return Call("hfconvcurve").array(x).array({0, 0, 0, len, 0, 0}).array({1.5}).scalar(0).run();
  };
  const double a = field(1.0), b = field(2.0);
  std::vector<double> ra(2000), rb(2000);
  std::thread ta([&] { for (double& r : ra) r = field(1.0); });
  std::thread tb([&] { for (double& r : rb) r = field(2.0); });
  ta.join();
  tb.join();
  for (double r : ra) ASSERT_EQ(r, a);
  for (double r : rb) ASSERT_EQ(r, b);
}

// ---- the other convolution primitives ----

TEST(ConvPoint, IsTheSumOfKernelsMinusThreshold) {
  const std::vector<double> v = {0, 0, 0, 1, 2, 3};
  const double f = Call("hfconvpoint").array({1, 1, 1}).array(v).array({1.5, 0.5}).scalar(0.2).run();
  const double k1 = 1.0 / std::pow(1 + 2.25 * 3, 2), k2 = 1.0 / std::pow(1 + 0.25 * 5, 2);
  EXPECT_NEAR(f, k1 + k2 - 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(Call("hfconvpoint").array({0, 0, 0}).array({0, 0, 0}).array({1e3}).scalar(0).run(), 1.0)
      << "the kernel is 1 at its point";
  EXPECT_DOUBLE_EQ(Call("hfconvpoint").array({1e300, 0, 0}).array({0, 0, 0}).array({1}).scalar(0.5).run(), -0.5);
}

TEST(ConvLineR, IsTheClampedLineFieldMinusTheFieldAtDistanceR) {
  // One segment: S = 1/R for R < 1; the threshold is the field at distance R from the middle of
  // an infinitely thin segment's plane, as the original defines it.
  const double R = 0.5, s = 2.0, l = 2.0;
  const std::vector<double> x = {1.0, 0.3, 0.0};
  const double f = Call("hfconvliner").array(x).array({0, 0, 0}).array({2, 0, 0}).scalar(R).run();
  const double line = static_cast<double>(reference_line({0, 0, 0}, {2, 0, 0}, s, x));
  const double pT2 = 1 + s * s * R * R, qT2 = pT2 + s * s * l * l;
  const double T = l / (2 * pT2 * qT2) + std::atan(s * l / std::sqrt(pT2)) / (2 * s * pT2 * std::sqrt(pT2));
  EXPECT_NEAR(f, std::min(line, 1.0) - T, 1e-13);
  // On the segment the field is clamped at 1.
  const double on = Call("hfconvliner").array({1, 0, 0}).array({0, 0, 0}).array({2, 0, 0}).scalar(0.1).run();
  EXPECT_LE(on, 1.0);
}

TEST(ConvArc, IsTheKernelIntegratedOverTheArcsAngle) {
  // Arcs of radius r in the xy plane of the frame turned about (0,0,1), centred at c. The
  // original's closed form integrates over the angle, not the arc length (its normalisation,
  // kept so values agree), and it converts degrees with PI = 3.141592, so the reference uses
  // that arc.
  const double kPiOriginal = 3.141592, rd = kPiOriginal / 180.0;
  const std::vector<double> c = {0.5, -0.2, 0.1};
  for (double r : {2.0, 0.7})
  for (double theta : {90.0, 180.0, 270.0}) {
    for (const std::vector<double>& p : {std::vector<double>{2.0, 1.0, 0.5}, {0.5, -0.2, 0.1}, {-1.0, 2.0, -0.5}, {2.5, -0.2, 0.1}}) {
      const double f = Call("hfconvarc")
                           .array(p).array(c).array({r}).array({theta}).array({0, 0, 1}).array({0}).array({1.2}).scalar(0)
                           .run();
      // The original turns by the angle + EPS about the axis + EPS (normalised); with this
      // axis that is a rotation by ~1e-6 degrees, included here for agreement.
      const long double eps = 1e-6L;
      long double ax = eps, ay = eps, az = 1 + eps;
      const long double len = std::sqrt(ax * ax + ay * ay + az * az);
      ax /= len; ay /= len; az /= len;
      const long double ang = -(0 + eps) * rd, co = std::cos(ang), si = std::sin(ang), oc = 1 - co;
      const long double rel[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
      const long double q[3] = {
          (co + ax * ax * oc) * rel[0] + (-az * si + ax * ay * oc) * rel[1] + (ay * si + az * ax * oc) * rel[2],
          (az * si + ax * ay * oc) * rel[0] + (co + ay * ay * oc) * rel[1] + (-ax * si + ay * az * oc) * rel[2],
          (-ay * si + az * ax * oc) * rel[0] + (ax * si + ay * az * oc) * rel[1] + (co + az * az * oc) * rel[2]};
      auto kernel = [&](long double t) {
        const long double dx = q[0] - r * std::cos(t), dy = q[1] - r * std::sin(t), dz = q[2];
        return cauchy_kernel(1.2L, dx * dx + dy * dy + dz * dz);
      };
      long double ref;
      if (theta <= 180.0) {
        ref = integrate(kernel, 0.0L, theta * rd, 4096);
      } else {  // the original's split: a half arc and the rest turned by -180 (original) degrees
        const long double half = 180.0L * rd;
        ref = integrate(kernel, 0.0L, half, 4096);
        const long double c2 = std::cos(-half), s2 = std::sin(-half);
        auto turned = [&](long double t) {
          const long double tx = c2 * q[0] - s2 * q[1], ty = s2 * q[0] + c2 * q[1];
          const long double dx = tx - r * std::cos(t), dy = ty - r * std::sin(t), dz = q[2];
          return cauchy_kernel(1.2L, dx * dx + dy * dy + dz * dz);
        };
        ref += integrate(turned, 0.0L, (theta - 180.0L) * rd, 4096);
      }
      EXPECT_NEAR(f, static_cast<double>(ref), 1e-9 * static_cast<double>(ref)) << "theta " << theta << " p " << p[0];
    }
  }
}

TEST(ConvArc, IsFiniteInThePlaneWhereTheOriginalDividesByZero) {
  // The original's formula divides by the arc-frame x coordinate; x = 0 is a removable
  // singularity that must give the limit, continuous with its neighbours.
  auto f = [](double x) {
    return Call("hfconvarc").array({x, 1.0, 0.3}).array({0, 0, 0}).array({1.0}).array({120.0}).array({0, 0, 1})
        .array({0}).array({1.5}).scalar(0).run();
  };
  const double at = f(0.0), left = f(-1e-7), right = f(1e-7);
  ASSERT_TRUE(std::isfinite(at));
  EXPECT_NEAR(at, left, 1e-6);
  EXPECT_NEAR(at, right, 1e-6);
}

TEST(ConvArc, WritesTheClampedThetaAndTheIncrementedAngleBack) {
  // As the original: theta over 180 (and over 360) comes back as 180, every angle gains EPS;
  // entries past the number of arcs (len(S)) are untouched.
  Call c("hfconvarc");
  c.array({0.4, 1.2, -0.3}).array({0, 0, 0, 1, 0, 0}).array({1.0, 0.5}).array({270, 400, 90})
      .array({0, 0, 1, 0, 1, 0}).array({0, 30, 5}).array({1.2, 2}).scalar(0);
  c.run();
  EXPECT_EQ(c.arg(3), (std::vector<double>{180, 180, 90}));
  EXPECT_EQ(c.arg(5), (std::vector<double>{0 + 1e-6, 30 + 1e-6, 5}));
  // A second call sees the changed arrays: the arcs are turned by EPS more, and the parts over
  // 180 degrees are gone.
  const std::vector<double> x = {0.4, 1.2, -0.3};
  auto arc = [&](std::vector<double> theta, std::vector<double> angle) {
    return Call("hfconvarc").array(x).array({0, 0, 0}).array({1.0}).array(std::move(theta)).array({0, 0, 1})
        .array(std::move(angle)).array({1.2}).scalar(0).run();
  };
  Call twice("hfconvarc");
  twice.array(x).array({0, 0, 0}).array({1.0}).array({270}).array({0, 0, 1}).array({0}).array({1.2}).scalar(0);
  const double first = twice.run();
  const double second = twice.run();
  EXPECT_EQ(twice.arg(5), (std::vector<double>{2e-6}));
  EXPECT_EQ(second, arc({180}, {1e-6}));
  EXPECT_GT(std::fabs(first - second), 1e-3 * std::fabs(first)) << "the second call lost the 90 degrees over 180";
}

long double reference_triangle(const Vec3& a, const Vec3& b, const Vec3& c, long double s, const Vec3& x) {
  // Integrate over the triangle a + u (b - a) + v (c - a), u, v >= 0, u + v <= 1.
  const Vec3 e1 = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2 = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const Vec3 n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  const long double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  auto inner = [&](long double u) {
    auto g = [&](long double v) {
      long double r2 = 0;
      for (int k = 0; k < 3; ++k) {
        const long double d = x[k] - (a[k] + u * e1[k] + v * e2[k]);
        r2 += d * d;
      }
      return cauchy_kernel(s, r2);
    };
    return integrate(g, 0.0L, 1.0L - u, 64);
  };
  return area2 * integrate(inner, 0.0L, 1.0L, 64);
}

TEST(ConvTriangle, IsSCubedTimesTheKernelIntegratedOverTheTriangle) {
  // The original's closed form integrates 1 / (1/S^2 + r^2)^2 and divides by S: S^3 times the
  // area integral of the kernel (its normalisation, kept so values agree).
  const std::vector<double> tri = {0, 0, 0, 2, 0, 0, 0.5, 1.5, 0.2};
  for (double s : {1.3, 0.6})
    for (const std::vector<double>& x : {std::vector<double>{0.5, 0.5, 1.0}, {3, 1, -1}, {0.7, 0.4, 0.05}}) {
      const double f = Call("hfconvtriangle").array(x).array(tri).array({s}).scalar(0).run();
      const long double ref = s * s * s * reference_triangle({0, 0, 0}, {2, 0, 0}, {0.5, 1.5, 0.2}, s, {x[0], x[1], x[2]});
      EXPECT_NEAR(f, static_cast<double>(ref), 1e-9 * static_cast<double>(ref));
    }
}

TEST(ConvTriangle, ADegenerateTriangleIsAModelError) {
  Call c("hfconvtriangle");
  c.array({0, 1, 0}).array({0, 0, 0, 1, 0, 0, 2, 0, 0}).array({1.0}).scalar(0.1);
  const double f = c.run();
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_TRUE(c.raised());
  EXPECT_EQ(c.error_kind(), ErrorKind::Model);
}

TEST(ConvMesh, IsTheSumOfItsTrianglesWithOneBasedIndices) {
  const std::vector<double> verts = {0, 0, 0, 2, 0, 0, 0.5, 1.5, 0.2, 2, 2, 0};
  const std::vector<double> x = {1, 1, 0.5};
  const double mesh = Call("hfconvmesh").array(x).array(verts).array({1, 2, 3, 2, 4, 3}).array({1.3, 0.8}).scalar(0.1).run();
  const double t1 = Call("hfconvtriangle").array(x).array({0, 0, 0, 2, 0, 0, 0.5, 1.5, 0.2}).array({1.3}).scalar(0).run();
  const double t2 = Call("hfconvtriangle").array(x).array({2, 0, 0, 2, 2, 0, 0.5, 1.5, 0.2}).array({0.8}).scalar(0).run();
  EXPECT_NEAR(mesh, t1 + t2 - 0.1, 1e-14);
}

TEST(ConvMesh, AVertexIndexOutsideTheListIsAnIndexError) {
  Call c("hfconvmesh");
  c.array({0, 0, 0}).array({0, 0, 0, 1, 0, 0, 0, 1, 0}).array({1, 2, 4}).array({1.0}).scalar(0);
  const double f = c.run();
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_TRUE(c.raised());
  EXPECT_EQ(c.error_kind(), ErrorKind::IndexRange);
}

}  // namespace
}  // namespace hfvox::lib::testing
