// The attribute library (hfA_*): setters write their output array in place; patterns,
// tables, interpolation and colour conversions against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "call.h"

namespace hfvox::lib::testing {
namespace {

TEST(Wave, MapsTheSineOntoTheIntervalOfItsBounds) {
  EXPECT_DOUBLE_EQ(Call("hfa_wave").scalar(0).scalar(0.2).scalar(0.8).scalar(3).run(), 0.5);
  EXPECT_NEAR(Call("hfa_wave").scalar(M_PI / 6).scalar(0.2).scalar(0.8).scalar(3).run(), 0.8, 1e-15);
  EXPECT_NEAR(Call("hfa_wave").scalar(M_PI / 6).scalar(0.8).scalar(0.2).scalar(3).run(), 0.8, 1e-15) << "bounds in any order";
}

TEST(SetColor, WritesRgbOnlyWhereTheObjectIsDefined) {
  Call in("hfa_setcolor");
  in.scalar(0.0).array({0, 0, 0}).scalar(0.1).scalar(0.2).scalar(0.3);
  EXPECT_EQ(in.run(), 1.0);
  EXPECT_EQ(in.arg(1), (std::vector<double>{0.1, 0.2, 0.3}));
  Call out("hfa_setcolor");
  out.scalar(-1e-9).array({5, 5, 5}).scalar(0.1).scalar(0.2).scalar(0.3);
  out.run();
  EXPECT_EQ(out.arg(1), (std::vector<double>{5, 5, 5}));
}

TEST(SetAttributes, CopiesAsManyValuesAsBothArraysHold) {
  Call c("hfa_setattributes");
  c.scalar(1).array({0, 0, 0, 0}).array({1, 2});
  c.run();
  EXPECT_EQ(c.arg(1), (std::vector<double>{1, 2, 0, 0}));
}

TEST(Union, ReturnsTheRUnionAndTakesTheAttributesOfTheObjectThePointIsIn) {
  auto run = [](double f1, double f2, double op) {
    Call c("hfa_union");
    c.scalar(f1).scalar(f2).array({9, 9}).array({1, 2}).array({3, 0}).scalar(op);
    const double u = c.run();
    EXPECT_DOUBLE_EQ(u, f1 + f2 + std::sqrt(f1 * f1 + f2 * f2));
    return c.arg(2);
  };
  EXPECT_EQ(run(1, -1, 0), (std::vector<double>{1, 2}));
  EXPECT_EQ(run(-1, 1, 0), (std::vector<double>{3, 0}));
  EXPECT_EQ(run(1, 1, 0), (std::vector<double>{1, 2}));
  EXPECT_EQ(run(1, 1, 1), (std::vector<double>{3, 0}));
  EXPECT_EQ(run(1, 1, 2), (std::vector<double>{4, 2}));
  EXPECT_EQ(run(1, 1, 3), (std::vector<double>{1, 0}));
  EXPECT_EQ(run(1, 1, 4), (std::vector<double>{3, 2}));
  EXPECT_EQ(run(-1, -1, 2), (std::vector<double>{9, 9})) << "outside both: untouched";
}

TEST(CheckerBoard, AlternatesBlockAndGapAttributes) {
  auto colour = [](std::vector<double> x) {
    Call c("hfa_checkerboard");
    c.array(std::move(x)).array({1, 1, 1}).array({0.5, 0.5, 0.5}).array({0, 0, 0}).array({1, 1, 1}).array({0, 0.5, 0});
    c.run();
    return c.arg(3);
  };
  EXPECT_EQ(colour({0.5, 0.5, 0.5}), (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(colour({1.2, 0.5, 0.5}), (std::vector<double>{0, 0.5, 0}));
  EXPECT_EQ(colour({2.0, 2.0, 2.0}), (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(colour({-0.6, 0.5, 0.5}), (std::vector<double>{1, 1, 1}));
}

TEST(LookUpTable, PicksTheRowOfTheIntervalAndTheLastRowOutsideTheEntries) {
  const std::vector<double> map = {0, 0, 1, 1, 2, 2}, entries = {0.0, 0.5, 1.0};
  auto row = [&](const char* name, double t) {
    Call c(name);
    c.scalar(t).array({-1, -1}).array(map).array(entries);
    c.run();
    return c.arg(1);
  };
  EXPECT_EQ(row("hfa_lookuptable", 0.0), (std::vector<double>{0, 0}));
  EXPECT_EQ(row("hfa_lookuptable", 0.7), (std::vector<double>{1, 1}));
  EXPECT_EQ(row("hfa_lookuptable", 1.5), (std::vector<double>{2, 2}));
  EXPECT_EQ(row("hfa_smoothlookuptable", 0.75), (std::vector<double>{1.5, 1.5}));
  EXPECT_EQ(row("hfa_smoothlookuptable", 0.25), (std::vector<double>{0.5, 0.5}));
  // Below the first entry the original copies the first row and then overwrites it with the
  // last, as for any t in no interval.
  EXPECT_EQ(row("hfa_lookuptable", -1), (std::vector<double>{2, 2}));
  EXPECT_EQ(row("hfa_smoothlookuptable", -1), (std::vector<double>{2, 2}));
  EXPECT_EQ(row("hfa_lookuptable", std::nextafter(0.0, -1.0)), (std::vector<double>{2, 2}));
}

TEST(Lerp, InterpolatesClampsAndReturnsTheParameter) {
  Call c("hfa_lerp");
  c.array({0, 0}).array({0, 10}).array({1, 20}).scalar(2).scalar(1).scalar(5);
  EXPECT_DOUBLE_EQ(c.run(), 0.25);
  EXPECT_EQ(c.arg(0), (std::vector<double>{0.25, 12.5}));
  Call below("hfa_lerp");
  below.array({0, 0}).array({0, 10}).array({1, 20}).scalar(0).scalar(1).scalar(5);
  EXPECT_DOUBLE_EQ(below.run(), -0.25);
  EXPECT_EQ(below.arg(0), (std::vector<double>{0, 10}));
}

TEST(Cerp, RunsLerpAsTheOriginalTableDoes) {
  Call cerp("hfa_cerp"), lerp("hfa_lerp");
  for (Call* c : {&cerp, &lerp}) c->array({0, 0}).array({0, 10}).array({1, 20}).scalar(2).scalar(1).scalar(5);
  EXPECT_EQ(cerp.run(), lerp.run());
  EXPECT_EQ(cerp.arg(0), lerp.arg(0));
}

TEST(Toolbox, ClampFloorStepPulseModulo) {
  EXPECT_EQ(Call("hfa_clamp").scalar(5).scalar(0).scalar(1).run(), 1.0);
  EXPECT_EQ(Call("hfa_clamp").scalar(-5).scalar(0).scalar(1).run(), 0.0);
  EXPECT_EQ(Call("hfa_clamp").scalar(0.3).scalar(0).scalar(1).run(), 0.3);
  EXPECT_EQ(Call("hfa_floor").scalar(2.7).run(), 2.0);
  EXPECT_EQ(Call("hfa_floor").scalar(-2.7).run(), -2.0) << "the original truncates toward zero";
  EXPECT_EQ(Call("hfa_step").scalar(0.5).scalar(1).run(), 0.0);
  EXPECT_EQ(Call("hfa_step").scalar(1).scalar(1).run(), 1.0);
  // hfA_Pulse(f, hi, lo): the original reads the second argument as the upper bound.
  EXPECT_EQ(Call("hfa_pulse").scalar(0.5).scalar(1).scalar(0).run(), 1.0);
  EXPECT_EQ(Call("hfa_pulse").scalar(0.5).scalar(0).scalar(1).run(), 0.0);
  EXPECT_DOUBLE_EQ(Call("hfa_modulo").scalar(7.5).scalar(2).run(), 1.5);
  EXPECT_DOUBLE_EQ(Call("hfa_modulo").scalar(-7.5).scalar(2).run(), 0.5) << "a modulo, not a remainder";
  Call zero("hfa_modulo");
  zero.scalar(1).scalar(0);
  EXPECT_TRUE(std::isfinite(zero.run()));
  EXPECT_EQ(zero.error_kind(), ErrorKind::DivisionByZero);
}

TEST(SmoothStep, IsTheCubicBetweenItsBoundsInBothCallForms) {
  EXPECT_EQ(Call("hfa_smoothstep").scalar(-1).scalar(0).scalar(2).run(), 0.0);
  EXPECT_EQ(Call("hfa_smoothstep").scalar(3).scalar(0).scalar(2).run(), 1.0);
  EXPECT_DOUBLE_EQ(Call("hfa_smoothstep").scalar(1).scalar(0).scalar(2).run(), 0.5);
  EXPECT_DOUBLE_EQ(Call("hfa_smoothstep").scalar(0.5).scalar(0).scalar(2).run(), 0.15625);
  // The original's six-argument form reads the last three.
  EXPECT_DOUBLE_EQ(Call("hfa_smoothstep").scalar(9).scalar(9).scalar(9).scalar(0.5).scalar(0).scalar(2).run(), 0.15625);
  const Function* f = find_function("hfa_smoothstep");
  const int four[] = {1, 1, 1, 1};
  EXPECT_NE(f->check(four, 4), nullptr);
}

TEST(Spline, PassesThroughTheInnerKnotsAndClampsOutside) {
  // Catmull-Rom through knots 0, 1, 4, 9, 16 (one value each): at t = 0 the second knot, at
  // the span boundary the third.
  const std::vector<double> knots = {0, 1, 4, 9, 16};
  auto at = [&](double x) {
    Call c("hfa_spline");
    c.array({-1}).array(knots).scalar(x).scalar(0).scalar(1);
    c.run();
    return c.arg(0)[0];
  };
  EXPECT_DOUBLE_EQ(at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(at(0.5), 4.0);
  EXPECT_DOUBLE_EQ(at(-0.1), 0.0);
  EXPECT_DOUBLE_EQ(at(1.1), 16.0);
  // Catmull-Rom reproduces quadratics: the knots are i^2 at i = 0..4 and t in [0, 1] maps to
  // i = 1 + 2 t, so t = 0.25 gives 1.5^2 and t = 0.8 gives 2.6^2.
  EXPECT_NEAR(at(0.25), 2.25, 1e-14);
  EXPECT_NEAR(at(0.8), 2.6 * 2.6, 1e-13);
}

// Found by fuzz_evaluate (fuzz/regressions/fuzz_evaluate/spline_at_a_nan_position): with an
// infinite bound the position is inf / inf, which must not reach the span's int conversion.
TEST(Spline, APositionThatIsNotANumberIsAModelErrorAndGivesTheFirstKnot) {
  const double inf = std::numeric_limits<double>::infinity();
  Call c("hfa_spline");
  c.array({-1}).array({3, 1, 4, 9, 16}).scalar(inf).scalar(0).scalar(inf);
  EXPECT_EQ(c.run(), 1.0);
  EXPECT_EQ(c.error_kind(), ErrorKind::Model);
  EXPECT_EQ(c.arg(0)[0], 3.0);
  Call nan_x("hfa_spline");
  nan_x.array({-1}).array({3, 1, 4, 9, 16}).scalar(std::nan("")).scalar(0).scalar(1);
  nan_x.run();
  EXPECT_TRUE(nan_x.raised());
}

TEST(Union, AnOperationCodeThatIsNotANumberCombinesNothing) {
  Call c("hfa_union");
  c.scalar(1).scalar(1).array({9, 9}).array({1, 2}).array({3, 0}).scalar(std::nan(""));
  c.run();
  EXPECT_EQ(c.arg(2), (std::vector<double>{9, 9}));
}

TEST(HsvRgb, ConvertPrimaryColoursBothWays) {
  auto hsv = [](std::vector<double> rgb) {
    Call c("hfa_rgbtohsv");
    c.array(std::move(rgb)).array({0, 0, 0});
    c.run();
    return c.arg(1);
  };
  auto rgb = [](std::vector<double> h) {
    Call c("hfa_hsvtorgb");
    c.array(std::move(h)).array({0, 0, 0});
    c.run();
    return c.arg(1);
  };
  EXPECT_EQ(hsv({1, 0, 0}), (std::vector<double>{0, 1, 1}));
  EXPECT_EQ(hsv({0, 1, 0}), (std::vector<double>{120, 1, 1}));
  EXPECT_EQ(hsv({0, 0, 0.5}), (std::vector<double>{240, 1, 0.5}));
  EXPECT_EQ(hsv({0.3, 0.3, 0.3}), (std::vector<double>{0, 0, 0.3}));
  EXPECT_EQ(rgb({0, 1, 1}), (std::vector<double>{1, 0, 0}));
  EXPECT_EQ(rgb({120, 1, 1}), (std::vector<double>{0, 1, 0}));
  EXPECT_EQ(rgb({-120, 1, 1}), (std::vector<double>{0, 0, 1})) << "hue wraps";
  EXPECT_EQ(rgb({720 + 120, 1, 1}), (std::vector<double>{0, 1, 0}));
  for (double v : rgb({1e300, 0.5, 0.5})) EXPECT_TRUE(std::isfinite(v)) << "no endless wrapping loop";
}

TEST(Circles, PickTheRowOfTheFractionalRadius) {
  Call c("hfa_circles");
  c.array({0, 2.25, 0}).array({-1}).array({10, 20}).array({0, 0.5, 1.0});
  c.run();
  EXPECT_EQ(c.arg(1), (std::vector<double>{10}));
  Call d("hfa_circles");
  d.array({0, 0, 3.75}).array({-1}).array({10, 20}).array({0, 0.5, 1.0});
  d.run();
  EXPECT_EQ(d.arg(1), (std::vector<double>{20}));
}

TEST(Circles, SetColorsAtTheLengthOfProbTo1Point1BeforeTheLookUp) {
  // Rows of 2 for the intervals [0, 0.5) and [0.5, 1): colors[3] (0-based, len(prob) = 3) is
  // the second row's second value, so the row read at |x| mod 1 = 0.75 ends in 1.1.
  Call c("hfa_circles");
  c.array({0, 0, 3.75}).array({-1, -1}).array({10, 20, 30, 40, 50}).array({0, 0.5, 1.0});
  c.run();
  EXPECT_EQ(c.arg(1), (std::vector<double>{30, 1.1}));
  EXPECT_EQ(c.arg(2), (std::vector<double>{10, 20, 30, 1.1, 50})) << "the caller's colors keep the 1.1";
}

TEST(Circles, WriteNothingIntoColorsWhenTheLengthOfProbIsPastItsEnd) {
  // The original writes out of bounds there.
  Call c("hfa_circles");
  c.array({0, 2.25, 0}).array({-1}).array({10, 20, 30}).array({0, 0.5, 1.0});
  c.run();
  EXPECT_EQ(c.arg(2), (std::vector<double>{10, 20, 30}));
  EXPECT_EQ(c.arg(1), (std::vector<double>{10}));
}

TEST(Crackles, SetColorsAtTheLengthOfProbTo1Point1ThenWriteOneOfTheTablesRows) {
  // colors[3] (len(prob) = 3) is the second row's second value.
  for (double x : {0.1, 1.3, -2.7, 5.5}) {
    Call c("hfa_crackles");
    c.array({x, 0.4 * x, 1.0}).array({-1, -1}).scalar(1.7).array({1, 1, 2, 2}).array({0.0, 0.5, 1.0});
    c.run();
    EXPECT_EQ(c.arg(3), (std::vector<double>{1, 1, 2, 1.1})) << x;
    const auto& out = c.arg(1);
    EXPECT_TRUE(out == (std::vector<double>{1, 1}) || out == (std::vector<double>{2, 1.1})) << x;
  }
  Call past("hfa_crackles");
  past.array({0.1, 0.2, 0.3}).array({-1}).scalar(1.7).array({1, 2, 3}).array({0.0, 0.5, 1.0});
  past.run();
  EXPECT_EQ(past.arg(3), (std::vector<double>{1, 2, 3})) << "index past the end: nothing written";
}

}  // namespace
}  // namespace hfvox::lib::testing
