#pragma once
// Structure of a stroke set without pixels: strokes that share end points form outlines; an
// outline is closed when every end point is shared by exactly two strokes.

#include <map>
#include <numeric>
#include <utility>
#include <vector>

#include "npr/stroke.h"

namespace npr::testing {

struct Outlines {
  int count = 0;        // connected sets of strokes
  int closedCount = 0;  // of which every end point joins exactly two strokes
};

inline Outlines outlinesOfLevel(const std::vector<Stroke>& strokes, int level) {
  std::vector<const Stroke*> mine;
  for (const Stroke& s : strokes) if (s.level == level) mine.push_back(&s);
  std::vector<int> parent(mine.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int i) { while (parent[i] != i) i = parent[i] = parent[parent[i]]; return i; };
  std::map<std::pair<double, double>, std::vector<int>> ends;
  for (int i = 0; i < int(mine.size()); ++i) {
    ends[{mine[i]->start.x, mine[i]->start.y}].push_back(i);
    ends[{mine[i]->end.x, mine[i]->end.y}].push_back(i);
  }
  for (const auto& [point, users] : ends)
    for (int u : users) parent[find(u)] = find(users.front());
  std::map<int, bool> closed;
  for (int i = 0; i < int(mine.size()); ++i) closed.emplace(find(i), true);
  for (const auto& [point, users] : ends)
    if (users.size() != 2) closed[find(users.front())] = false;
  Outlines out;
  out.count = int(closed.size());
  for (const auto& [root, isClosed] : closed) out.closedCount += isClosed ? 1 : 0;
  return out;
}

inline int countSide(const std::vector<Stroke>& strokes, int level, StrokeSide side) {
  int n = 0;
  for (const Stroke& s : strokes) n += (s.level == level && s.side == side) ? 1 : 0;
  return n;
}

// The curve's point at t = 1/2 (a quadratic Bezier).
inline StrokePoint curveMiddle(const Stroke& s) {
  return {0.25 * s.start.x + 0.5 * s.control.x + 0.25 * s.end.x,
          0.25 * s.start.y + 0.5 * s.control.y + 0.25 * s.end.y};
}

}  // namespace npr::testing
