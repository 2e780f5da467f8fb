#include "stroke_contours.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace npr::detail {
namespace {

// A maximal horizontal run [x0, x1] (inclusive) of pixels in the region, on row y.
struct Run {
  int x0 = 0;
  int x1 = 0;
  int y = 0;
  int indexInRow = 0;
  int chain = -1;
};

// The region boundary sits on pixel edges: left of the first pixel, right of the last one,
// at the height of the row's pixel centres.
StrokePoint leftPoint(const Run& r) { return {double(r.x0), r.y + 0.5}; }
StrokePoint rightPoint(const Run& r) { return {double(r.x1 + 1), r.y + 0.5}; }

class UnionFind {
 public:
  void reset(int n) {
    parent_.resize(std::size_t(n));
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int find(int i) {
    while (parent_[std::size_t(i)] != i) {
      parent_[std::size_t(i)] = parent_[std::size_t(parent_[std::size_t(i)])];
      i = parent_[std::size_t(i)];
    }
    return i;
  }
  void unite(int a, int b) { parent_[std::size_t(find(a))] = find(b); }

 private:
  std::vector<int> parent_;
};

class LevelContourBuilder {
 public:
  LevelContourBuilder(const LevelMapView& map, int level, int rowSpacing, bool closeBelow)
      : map_(map), level_(level), spacing_(rowSpacing), closeBelow_(closeBelow) {}

  std::vector<ContourPiece> build() {
    findRuns();
    // Row pairs (y - 1, y) for y = 0..H: the pairs (-1, 0) and (H - 1, H) have an empty side,
    // which is the image border: chains start and end there without a cap.
    for (int y = 0; y <= map_.height; ++y) linkRows(y);
    for (const auto& chain : chains_) addSidePieces(chain);
    return std::move(pieces_);
  }

 private:
  void findRuns() {
    rowStart_.assign(std::size_t(map_.height) + 1, 0);
    for (int y = 0; y < map_.height; ++y) {
      rowStart_[std::size_t(y)] = int(runs_.size());
      const std::uint8_t* row = map_.levels + std::size_t(y) * std::size_t(map_.width);
      int x = 0;
      while (x < map_.width) {
        if (row[x] < level_) { ++x; continue; }
        Run r;
        r.x0 = x;
        while (x < map_.width && row[x] >= level_) ++x;
        r.x1 = x - 1;
        r.y = y;
        r.indexInRow = int(runs_.size()) - rowStart_[std::size_t(y)];
        runs_.push_back(r);
      }
    }
    rowStart_[std::size_t(map_.height)] = int(runs_.size());
  }

  std::pair<int, int> rowRange(int y) const {
    if (y < 0 || y >= map_.height) return {0, 0};
    return {rowStart_[std::size_t(y)], rowStart_[std::size_t(y) + 1]};
  }

  // Groups the runs of rows y - 1 (above) and y (below) into 8-connected groups and turns
  // each group into chain continuations, chain ends, joins and caps.
  void linkRows(int y) {
    const auto [a0, a1] = rowRange(y - 1);
    const auto [b0, b1] = rowRange(y);
    const int p = a1 - a0;
    const int q = b1 - b0;
    if (p + q == 0) return;
    groups_.reset(p + q);  // above runs are 0..p-1, below runs p..p+q-1
    int j = 0;
    for (int i = 0; i < p; ++i) {
      const Run& a = runs_[std::size_t(a0 + i)];
      while (j < q && runs_[std::size_t(b0 + j)].x1 < a.x0 - 1) ++j;
      for (int k = j; k < q && runs_[std::size_t(b0 + k)].x0 <= a.x1 + 1; ++k) groups_.unite(i, p + k);
    }
    // Members by group, in x order within each row (runs are already sorted by x).
    members_.clear();
    for (int i = 0; i < p + q; ++i) members_.push_back({groups_.find(i), i});
    std::stable_sort(members_.begin(), members_.end(),
                     [](const auto& l, const auto& r) { return l.first < r.first; });
    const bool imageTop = y == 0;
    const bool imageBottom = y == map_.height;
    for (std::size_t s = 0; s < members_.size();) {
      std::size_t e = s;
      above_.clear();
      below_.clear();
      while (e < members_.size() && members_[e].first == members_[s].first) {
        const int m = members_[e].second;
        if (m < p) above_.push_back(a0 + m); else below_.push_back(b0 + (m - p));
        ++e;
      }
      linkGroup(y, imageTop, imageBottom);
      s = e;
    }
  }

  void linkGroup(int y, bool imageTop, bool imageBottom) {
    const std::size_t p = above_.size();
    const std::size_t q = below_.size();
    if (p == 1 && q == 1) {  // the chain goes on
      Run& b = runs_[std::size_t(below_[0])];
      b.chain = runs_[std::size_t(above_[0])].chain;
      chains_[std::size_t(b.chain)].push_back(below_[0]);
      return;
    }
    for (int b : below_) startChain(b);
    if (p == 0) {  // nothing above: the region is closed above, unless the frame cuts it
      if (!imageTop) addCap(StrokeSide::Top, runs_[std::size_t(below_[0])]);
      return;
    }
    if (q == 0) {
      if (!imageBottom && closeBelow_) addCap(StrokeSide::Bottom, runs_[std::size_t(above_[0])]);
      return;
    }
    // A split (several runs above one) or a merge (several below): the outer lines go on
    // across the row boundary; the notch between neighbouring branches is closed by a cap
    // on the far side (a top line above a fork, a bottom line below a merge).
    const Run& firstAbove = runs_[std::size_t(above_.front())];
    const Run& lastAbove = runs_[std::size_t(above_.back())];
    const Run& firstBelow = runs_[std::size_t(below_.front())];
    const Run& lastBelow = runs_[std::size_t(below_.back())];
    const int keyRow = (y - 1) / spacing_;
    if (!(firstAbove.x0 == 0 && firstBelow.x0 == 0))
      pieces_.push_back({StrokeSide::Left, ContourPieceKind::Join, leftPoint(firstAbove),
                         leftPoint(firstBelow), keyRow, firstAbove.indexInRow});
    if (!(lastAbove.x1 == map_.width - 1 && lastBelow.x1 == map_.width - 1))
      pieces_.push_back({StrokeSide::Right, ContourPieceKind::Join, rightPoint(lastAbove),
                         rightPoint(lastBelow), keyRow, lastAbove.indexInRow});
    for (std::size_t i = 0; i + 1 < p; ++i) {
      const Run& l = runs_[std::size_t(above_[i])];
      const Run& r = runs_[std::size_t(above_[i + 1])];
      pieces_.push_back({StrokeSide::Top, ContourPieceKind::Cap, rightPoint(l), leftPoint(r),
                         l.y / spacing_, l.indexInRow});
    }
    if (closeBelow_) {
      for (std::size_t i = 0; i + 1 < q; ++i) {
        const Run& l = runs_[std::size_t(below_[i])];
        const Run& r = runs_[std::size_t(below_[i + 1])];
        pieces_.push_back({StrokeSide::Bottom, ContourPieceKind::Cap, rightPoint(l), leftPoint(r),
                           l.y / spacing_, l.indexInRow});
      }
    }
  }

  void startChain(int run) {
    runs_[std::size_t(run)].chain = int(chains_.size());
    chains_.push_back({run});
  }

  void addCap(StrokeSide side, const Run& r) {
    pieces_.push_back({side, ContourPieceKind::Cap, leftPoint(r), rightPoint(r), r.y / spacing_,
                       r.indexInRow});
  }

  // Boundary x of a chain's line at its i-th row: at the chain's ends the row's own value (so
  // caps and joins meet it exactly), inside the mean over the rows i-1..i+1 (a sub-pixel
  // position that takes the edge off the pixel staircase).
  double lineX(const std::vector<int>& chain, std::size_t i, StrokeSide side) const {
    auto x = [&](std::size_t k) {
      const Run& r = runs_[std::size_t(chain[k])];
      return side == StrokeSide::Left ? double(r.x0) : double(r.x1 + 1);
    };
    if (i == 0 || i + 1 == chain.size()) return x(i);
    return (x(i - 1) + x(i) + x(i + 1)) / 3.0;
  }

  bool onBorder(const Run& r, StrokeSide side) const {
    return side == StrokeSide::Left ? r.x0 == 0 : r.x1 == map_.width - 1;
  }

  // Left_Line and Right_Line of one chain: points on its first row, on every sample row
  // (y % spacing == 0) inside, and on its last row, joined in order.
  void addSidePieces(const std::vector<int>& chain) {
    if (chain.size() < 2) return;
    const int top = runs_[std::size_t(chain.front())].y;
    samples_.clear();
    samples_.push_back(0);
    for (std::size_t i = 1; i + 1 < chain.size(); ++i)
      if ((top + int(i)) % spacing_ == 0) samples_.push_back(i);
    samples_.push_back(chain.size() - 1);
    for (StrokeSide side : {StrokeSide::Left, StrokeSide::Right}) {
      for (std::size_t s = 0; s + 1 < samples_.size(); ++s) {
        const std::size_t i = samples_[s];
        const std::size_t k = samples_[s + 1];
        const Run& from = runs_[std::size_t(chain[i])];
        const Run& to = runs_[std::size_t(chain[k])];
        if (onBorder(from, side) && onBorder(to, side)) continue;  // the frame, not a contour
        const std::size_t mid = (i + k) / 2;
        const Run& m = runs_[std::size_t(chain[mid])];
        pieces_.push_back({side, ContourPieceKind::Side, {lineX(chain, i, side), from.y + 0.5},
                           {lineX(chain, k, side), to.y + 0.5}, m.y / spacing_, m.indexInRow});
      }
    }
  }

  const LevelMapView& map_;
  const int level_;
  const int spacing_;
  const bool closeBelow_;
  std::vector<Run> runs_;
  std::vector<int> rowStart_;
  std::vector<std::vector<int>> chains_;
  std::vector<ContourPiece> pieces_;
  UnionFind groups_;
  std::vector<std::pair<int, int>> members_;
  std::vector<int> above_;
  std::vector<int> below_;
  std::vector<std::size_t> samples_;
};

}  // namespace

std::uint64_t contourKey(const ContourPiece& piece) {
  // 2 bits kind, 2 bits side, 30 bits row interval, 30 bits rank: unique for any image that
  // fits in memory.
  return (std::uint64_t(piece.kind) << 62) | (std::uint64_t(piece.side) << 60) |
         (std::uint64_t(std::uint32_t(piece.keyRow) & 0x3fffffffu) << 30) |
         std::uint64_t(std::uint32_t(piece.keyRank) & 0x3fffffffu);
}

std::vector<ContourPiece> levelContourPieces(const LevelMapView& map, int level, int rowSpacing,
                                             bool closeBottom) {
  return LevelContourBuilder(map, level, rowSpacing, closeBottom).build();
}

}  // namespace npr::detail
