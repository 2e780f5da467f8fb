#pragma once
// The paper's grain under pencil and chalk strokes: a smooth value noise fixed to the image
// (the paper does not move with the strokes), seeded by the style's seed.

#include <cstdint>

namespace npr::detail {

// Value noise in [0, 1] at pixel position (x, y): hashed lattice values every `cell` pixels,
// blended with the smoothstep 3s^2 - 2s^3 in x and y.
double paperGrain(double x, double y, double cell, std::uint64_t seed);

// What reaches the paper of a pencil stroke's coverage at a pixel centre: a fine two-scale
// grain, between 0.3 and 1 of the coverage (never a gap: graphite catches on every fibre).
double pencilGrain(double x, double y, std::uint64_t seed);

// Chalk marks only the raised grain: 0 where a coarse grain is below 0.35 (a gap), rising to 1
// where it is above 0.6 (smoothstep between), so a chalk line is broken along its length.
double chalkGrain(double x, double y, std::uint64_t seed);

}  // namespace npr::detail
