#pragma once
// Contour extraction for the stroke method (thesis Figure 7): the straight pieces between
// neighbouring contour points of one level, before they are bent into strokes.

#include <cstdint>
#include <vector>

#include "npr/stroke.h"
#include "npr/stroke_images.h"

namespace npr::detail {

// What a piece joins: two sample points of one chain's line, the ends of two chains at a
// split or merge, or the two ends of a row (a top or bottom line).
enum class ContourPieceKind : std::uint8_t { Side, Join, Cap };

struct ContourPiece {
  StrokeSide side = StrokeSide::Left;
  ContourPieceKind kind = ContourPieceKind::Side;
  StrokePoint from;
  StrokePoint to;
  int keyRow = 0;   // sample interval: a row of the piece divided by the level's row spacing
  int keyRank = 0;  // index of the piece's run among the level's runs on that row
};

// The frame-independent identity of a piece (kind, side, keyRow, keyRank), packed.
std::uint64_t contourKey(const ContourPiece& piece);

// All pieces of the region "level >= level" of the map, sampled every rowSpacing rows;
// closeBottom false leaves out the bottom lines.
std::vector<ContourPiece> levelContourPieces(const LevelMapView& map, int level, int rowSpacing,
                                             bool closeBottom);

}  // namespace npr::detail
