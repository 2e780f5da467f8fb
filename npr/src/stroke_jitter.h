#pragma once
// `jitter J`: the hand's shake, as a random move of each of a stroke's three Bezier points.

#include <cstdint>

#include "npr/stroke.h"

namespace npr::detail {

// The stroke with start, control and end each moved by its own vector, uniform in the disc of
// radius J, drawn from a hash of (seed, level, identity, point). The curve is a convex
// combination of its three points, so no point of it moves by more than J. identity: the
// stroke's contour key (coherent) or its index in drawing order (not coherent).
Stroke jitteredStroke(const Stroke& stroke, double jitter, std::uint64_t seed, std::uint64_t identity);

}  // namespace npr::detail
