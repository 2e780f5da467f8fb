#pragma once
// A stroke's centre line as the rasterizer draws it: the Bezier flattened into short pieces,
// each vertex with the width the stroke has there (taper, and for ink the curvature).

#include <vector>

#include "npr/stroke.h"
#include "npr/stroke_style.h"

namespace npr::detail {

struct PathVertex {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;  // pixels
  double along = 0.0;  // arc length from the stroke's start, pixels
};

// Share of the full width at arc-length share s in [0, 1] of a stroke with taper T:
// min(1, s / (T/2), (1 - s) / (T/2)), and 1 everywhere for T = 0.
double taperFactor(double s, double taper);

// Width factor of an ink line at curvature kappa (1/pixels): (kappa R)^(1/3), kept in
// [0.5, 1.5]. The cube root is the two-thirds power law of drawing movements (Lacquaniti,
// Terzuolo and Viviani 1983: the hand's speed goes as curvature^(-1/3)), taking the ink laid
// per length as inversely proportional to that speed; R is the curve radius drawn at the
// level's own width.
double inkWidthFactor(double curvature, double radius);

// Curvature |B' x B''| / |B'|^3 of the stroke's quadratic Bezier at parameter t (0 where B'
// vanishes).
double bezierCurvature(const Stroke& stroke, double t);

// The flattened centre line: pieces of at most about 1.5 px of the control polygon's length
// (the chord error stays far below a pixel for the bends strokes have), with widths
// stroke.width * taperFactor * (ink: inkWidthFactor(curvature, inkRadius)).
std::vector<PathVertex> strokePath(const Stroke& stroke, const StrokeLevelStyle& look, double inkRadius);

}  // namespace npr::detail
