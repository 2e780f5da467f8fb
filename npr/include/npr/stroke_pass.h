#pragma once
// The stroke pass (thesis 4.4): after all pixels of a frame are traced, turn the frame's
// level map into contour strokes and draw them, anti-aliased, over the traced image.
//
// For every level k the region "level >= k" is cut into row runs; runs linked 8-connectedly
// from row to row form chains (a chain ends where the region splits or merges). Each chain
// gives a Left_Line and a Right_Line (leftmost and rightmost boundary per sampled row,
// Figure 7); neighbouring points are joined by strokes bowing outward; where the region is
// closed above (below) inside the image a top (bottom) line joins the ends (Figure 8 b, c);
// at a split the outer lines continue and the notch between the branches gets a top line,
// so two plumes give two outlines above the fork and never a stroke across the gap. Lines on
// the image border (where the region is cut by the frame, not closed by its contour) are not
// drawn. Everything is deterministic and single-threaded: the same map and style give the
// same strokes and pixels whatever the renderer's thread count.
//
// All three functions throw std::invalid_argument on a bad style (strokeStyleError) or when
// the level map and the image disagree in size, with a message naming the values.

#include <vector>

#include "npr/stroke.h"
#include "npr/stroke_images.h"
#include "npr/stroke_style.h"

namespace npr {

// All strokes of the map, level by level from the outermost, each with its keep choice and,
// for a level with jitter, its shaken points.
std::vector<Stroke> extractStrokes(const LevelMapView& levels, const StrokeStyle& style);

// Draws the kept strokes into the image: per level, coverage = max over the level's strokes
// (so joints are not darkened twice), drawn with the level's taper and brush, then composited
// with the level's colour (`colour auto`: laid over `background` pixel by pixel); deeper levels
// go on top. Cost is proportional to the strokes' area (length x width).
void drawStrokes(const std::vector<Stroke>& strokes, const StrokeStyle& style,
                 const RgbaImageView& image, const BackgroundView& background = {});

// extractStrokes then drawStrokes; returns the strokes for whoever wants the geometry.
std::vector<Stroke> applyStrokePass(const LevelMapView& levels, const StrokeStyle& style,
                                    const RgbaImageView& image, const BackgroundView& background = {});

}  // namespace npr
