// Silhouettes and suggestive contours inside a level's region (see ink_lines.h).
#include "npr/ink_lines.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <cstring>
#include <unordered_map>

#include "npr/row_bands.h"
#include "stroke_raster.h"

namespace npr {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
bool finite(float v) { return std::isfinite(v); }

const Float3& stepOf(const SurfaceSample& s, EdgeAxis axis) { return axis == EdgeAxis::Right ? s.stepRight : s.stepDown; }

bool bothShow(const SurfaceSample& a, const SurfaceSample& b) { return a.level != 0 && a.level == b.level; }

// A marked edge: where along it (0 at a, 1 at b) the line crosses, and how wide it is there.
struct EdgeMark {
  bool on = false;
  double at = 0.5;
  double worldPerPixel = kNaN;
};

// Per pixel of two consecutive rows (y and y + 1: the pixels of one row of cells), the marks of
// its edges to the right and below, for one kind of line; row y + 2 takes row y's place.
class EdgeMarks {
 public:
  explicit EdgeMarks(int width) : width_(width), marks_(std::size_t(width) * 4) {}
  EdgeMark& at(int x, int y, EdgeAxis axis) {
    return marks_[(std::size_t(y & 1) * std::size_t(width_) + std::size_t(x)) * 2 + (axis == EdgeAxis::Right ? 0 : 1)];
  }

 private:
  int width_;
  std::vector<EdgeMark> marks_;
};

EdgeMark silhouetteMark(const SurfaceSample& a, const SurfaceSample& b, EdgeAxis axis) {
  EdgeMark m;
  if (!bothShow(a, b)) return m;
  if (depthJumpBetween(a, b, axis)) {
    const bool aNearer = dot(b.point.vec() - a.point.vec(), a.toCamera.vec()) < 0;
    m.on = true;
    m.worldPerPixel = (aNearer ? a : b).worldPerPixel;
  } else if (facingFlipsBetween(a, b)) {
    m.on = true;
    m.at = double(a.facing) / (double(a.facing) - double(b.facing));
    m.worldPerPixel = 0.5 * (double(a.worldPerPixel) + double(b.worldPerPixel));
  }
  return m;
}

// Two pixels show one smooth piece of surface: the same level and no silhouette between them.
bool connected(const SurfaceSample& a, const SurfaceSample& b, EdgeAxis axis) {
  return bothShow(a, b) && !depthJumpBetween(a, b, axis) && !facingFlipsBetween(a, b);
}

}  // namespace

bool depthJumpBetween(const SurfaceSample& a, const SurfaceSample& b, EdgeAxis axis) {
  if (!bothShow(a, b)) return false;
  const double f = std::fmax(a.worldPerPixel, b.worldPerPixel);
  if (!(f > 0) || !std::isfinite(f)) return false;
  Vec3 view = a.toCamera.vec() + b.toCamera.vec();
  view = (1.0 / std::sqrt(dot(view, view))) * view;
  const double deeper = -dot(b.point.vec() - a.point.vec(), view);  // b's depth minus a's
  const bool aNearer = deeper > 0;
  const SurfaceSample& near = aNearer ? a : b;
  const SurfaceSample& far = aNearer ? b : a;
  const Float3& farStep = stepOf(far, axis);
  if (!finite(farStep.x)) return false;  // the farther pixel grazes its own surface
  const double farPredicts = std::fabs(dot(farStep.vec(), view));
  if (!(std::fabs(deeper) > kJumpRatio * farPredicts + kJumpMargin * f)) return false;
  // The nearer surface turned away: its tangent plane does not come towards the camera on the
  // way to the farther pixel (a grazing plane, whose step is unknown, is as turned as can be).
  const Float3& nearStep = stepOf(near, axis);
  if (!finite(nearStep.x)) return true;
  const double towardFar = aNearer ? 1.0 : -1.0;  // the step leads from a to b
  const double recedes = -towardFar * dot(nearStep.vec(), view);
  return recedes > -kJumpMargin * f;
}

bool facingFlipsBetween(const SurfaceSample& a, const SurfaceSample& b) {
  if (!bothShow(a, b) || !finite(a.facing) || !finite(b.facing)) return false;
  return (a.facing > 0 && b.facing < 0) || (a.facing < 0 && b.facing > 0);
}

namespace {

// One [1 2 1] / 4 pass of the smoothing along `axis` over the rows [y0, y1): `in` to `out`.
void smoothAlong(const SurfaceImageView& view, EdgeAxis axis, const std::vector<double>& k, std::vector<double>& pass,
                 int y0, int y1) {
  const int W = view.width, H = view.height;
  const int dx = axis == EdgeAxis::Right ? 1 : 0, dy = 1 - dx;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(W) + std::size_t(x);
      double sum = 2 * k[i], weight = 2;
      if (!std::isfinite(sum)) { pass[i] = k[i]; continue; }
      const SurfaceSample& s = view.at(x, y);
      if (x + dx < W && y + dy < H && connected(s, view.at(x + dx, y + dy), axis)) {
        const double v = k[i + std::size_t(dx + dy * W)];
        if (std::isfinite(v)) sum += v, weight += 1;
      }
      if (x - dx >= 0 && y - dy >= 0 && connected(view.at(x - dx, y - dy), s, axis)) {
        const double v = k[i - std::size_t(dx + dy * W)];
        if (std::isfinite(v)) sum += v, weight += 1;
      }
      pass[i] = sum / weight;
    }
}

}  // namespace

std::vector<double> smoothedRadialCurvature(const SurfaceImageView& view, int threads) {
  const int W = view.width, H = view.height;
  std::vector<double> k(std::size_t(W) * std::size_t(H)), pass(k.size());
  // A pixel without a surface has no curvature, whatever its sample's other fields hold.
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = view.samples[i].level != 0 ? view.samples[i].radialCurvature : kNaN;
  // [1 2 1] / 4 along x, then along y, over the neighbours on the same surface (weights renormalised)
  for (EdgeAxis axis : {EdgeAxis::Right, EdgeAxis::Down}) {
    forEachRowBand(0, H, threads, [&](int, int y0, int y1) { smoothAlong(view, axis, k, pass, y0, y1); });
    k.swap(pass);
  }
  return k;
}

std::vector<double> radialCurvatureDerivatives(const SurfaceImageView& view, const std::vector<double>& curvature,
                                               int threads) {
  const int W = view.width, H = view.height;
  std::vector<double> out(std::size_t(W) * std::size_t(H), kNaN);
  auto kappa = [&](int x, int y) { return curvature[std::size_t(y) * std::size_t(W) + std::size_t(x)]; };
  // The curvature's change per pixel along one axis, from the neighbours on the same surface.
  auto slope = [&](int x, int y, int dx, int dy) {
    const SurfaceSample& s = view.at(x, y);
    const EdgeAxis axis = dx != 0 ? EdgeAxis::Right : EdgeAxis::Down;
    const bool after = x + dx < W && y + dy < H && connected(s, view.at(x + dx, y + dy), axis) &&
                       std::isfinite(kappa(x + dx, y + dy));
    const bool before = x - dx >= 0 && y - dy >= 0 && connected(view.at(x - dx, y - dy), s, axis) &&
                        std::isfinite(kappa(x - dx, y - dy));
    if (after && before) return 0.5 * (kappa(x + dx, y + dy) - kappa(x - dx, y - dy));
    if (after) return kappa(x + dx, y + dy) - kappa(x, y);
    if (before) return kappa(x, y) - kappa(x - dx, y - dy);
    return kNaN;
  };
  forEachRowBand(0, H, threads, [&](int, int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = 0; x < W; ++x) {
        const SurfaceSample& s = view.at(x, y);
        if (s.level == 0 || !std::isfinite(kappa(x, y)) || !s.hasSteps()) continue;
        // w = a stepRight + b stepDown, least squares in the tangent plane
        const Vec3 r = s.stepRight.vec(), d = s.stepDown.vec(), w = s.radial.vec();
        const double rr = dot(r, r), rd = dot(r, d), dd = dot(d, d), rw = dot(r, w), dw = dot(d, w);
        const double det = rr * dd - rd * rd;
        if (!(det > 1e-12 * rr * dd)) continue;
        const double a = (rw * dd - dw * rd) / det, b = (dw * rr - rw * rd) / det;
        out[std::size_t(y) * std::size_t(W) + std::size_t(x)] = a * slope(x, y, 1, 0) + b * slope(x, y, 0, 1);
      }
  });
  return out;
}

namespace {

void requireView(const SurfaceImageView& view) {
  if (view.width < 0 || view.height < 0 || (view.samples == nullptr && view.width > 0 && view.height > 0))
    throw std::invalid_argument("ink lines: the surface view of " + std::to_string(view.width) + "x" +
                                std::to_string(view.height) + " has no samples");
}

// A suggestive contour's mark: kappa_r changes sign along a connected edge and the
// interpolated derivative, times the squared camera distance, exceeds the threshold.
class SuggestiveMarks {
 public:
  SuggestiveMarks(const SurfaceImageView& view, double threshold, int threads)
      : view_(view),
        threshold_(threshold),
        kappa_(smoothedRadialCurvature(view, threads)),
        derivative_(radialCurvatureDerivatives(view, kappa_, threads)) {}

  EdgeMark operator()(int x, int y, EdgeAxis axis) const {
    EdgeMark m;
    const int bx = axis == EdgeAxis::Right ? x + 1 : x, by = axis == EdgeAxis::Right ? y : y + 1;
    const SurfaceSample& a = view_.at(x, y);
    const SurfaceSample& b = view_.at(bx, by);
    const double ka = kappa_[index(x, y)], kb = kappa_[index(bx, by)];
    if (!std::isfinite(ka) || !std::isfinite(kb) || (ka < 0) == (kb < 0) || !connected(a, b, axis)) return m;
    const double at = ka / (ka - kb);
    const double sa = strength(x, y), sb = strength(bx, by);
    const double s = std::isfinite(sa) && std::isfinite(sb) ? sa + at * (sb - sa) : (std::isfinite(sa) ? sa : sb);
    if (!(s > threshold_)) return m;
    m.on = true;
    m.at = at;
    m.worldPerPixel = 0.5 * (double(a.worldPerPixel) + double(b.worldPerPixel));
    return m;
  }

 private:
  std::size_t index(int x, int y) const { return std::size_t(y) * std::size_t(view_.width) + std::size_t(x); }
  double strength(int x, int y) const {
    const double l = view_.at(x, y).cameraDistance;
    return derivative_[index(x, y)] * l * l;
  }
  const SurfaceImageView& view_;
  double threshold_;
  std::vector<double> kappa_, derivative_;
};

StrokePoint markPoint(int x, int y, EdgeAxis axis, const EdgeMark& m) {
  return axis == EdgeAxis::Right ? StrokePoint{x + 0.5 + m.at, y + 0.5} : StrokePoint{x + 0.5, y + 0.5 + m.at};
}

// Joins the marks cell by cell of the grid of pixel centres (cell (x, y): pixels x..x+1, y..y+1),
// for the cells of row y.
void joinMarks(EdgeMarks& marks, int W, int y, const LineStyle& style, InkLineKind kind, std::vector<InkSegment>& out) {
  struct Point {
    StrokePoint at;
    double width;
  };
  for (int x = 0; x + 1 < W; ++x) {
    Point points[4];
    int n = 0;
    const struct { int x, y; EdgeAxis axis; } edges[4] = {
        {x, y, EdgeAxis::Right}, {x + 1, y, EdgeAxis::Down}, {x, y + 1, EdgeAxis::Right}, {x, y, EdgeAxis::Down}};
    for (const auto& e : edges) {
      const EdgeMark& m = marks.at(e.x, e.y, e.axis);
      if (m.on) points[n++] = {markPoint(e.x, e.y, e.axis, m), pixelWidth(style.width, style.units, m.worldPerPixel)};
    }
    if (n == 2) out.push_back({points[0].at, points[1].at, 0.5 * (points[0].width + points[1].width), kind});
    if (n < 3) continue;
    StrokePoint c{0, 0};
    for (int i = 0; i < n; ++i) c = {c.x + points[i].at.x / n, c.y + points[i].at.y / n};
    for (int i = 0; i < n; ++i) out.push_back({points[i].at, c, points[i].width, kind});
  }
}

// Drops the pieces of line (segments joined end to end) shorter than kMinLineLength in all.
void dropShortPieces(std::vector<InkSegment>& segments, std::size_t first) {
  const std::size_t n = segments.size() - first;
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::unordered_map<std::uint64_t, std::size_t> owner;  // an end point's bits -> a segment there
  auto key = [](const StrokePoint& p) {
    const float x = float(p.x), y = float(p.y);  // ends are sums of pixel centres and fractions
    std::uint32_t a, b;
    std::memcpy(&a, &x, 4), std::memcpy(&b, &y, 4);
    return (std::uint64_t(a) << 32) | b;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (const StrokePoint& p : {segments[first + i].from, segments[first + i].to}) {
      const auto [at, fresh] = owner.emplace(key(p), i);
      if (!fresh) parent[find(i)] = find(at->second);
    }
  std::vector<double> length(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const InkSegment& g = segments[first + i];
    length[find(i)] += std::hypot(g.to.x - g.from.x, g.to.y - g.from.y);
  }
  std::size_t kept = first;
  for (std::size_t i = 0; i < n; ++i)
    if (length[find(i)] >= kMinLineLength) segments[kept++] = segments[first + i];
  segments.resize(kept);
}

}  // namespace

namespace {

// The segments of one kind of line, from markOf(x, y, axis), the mark of pixel (x, y)'s edge to
// its neighbour along `axis` (inside the frame), appended to `out`. Each band of cell rows marks
// the edges of its own pixel rows and joins its own cells, from the read-only samples; the
// bands' segments, one after the other, come in the order one thread finds them.
template <class MarkOf>
void findLines(const SurfaceImageView& view, const LineStyle& style, InkLineKind kind, int threads,
               const MarkOf& markOf, std::vector<InkSegment>& out) {
  const int W = view.width, cellRows = view.height - 1;
  std::vector<std::vector<InkSegment>> found(std::size_t(rowBandCount(cellRows, threads)));
  forEachRowBand(0, cellRows, threads, [&](int band, int c0, int c1) {
    // Cells of rows c0..c1-1 join pixel rows c0..c1: the marks of a pixel row's edges to the
    // right, and below where a cell of the band lies there.
    EdgeMarks marks(W);
    auto markRow = [&](int y) {
      for (int x = 0; x < W; ++x) {
        marks.at(x, y, EdgeAxis::Right) = x + 1 < W ? markOf(x, y, EdgeAxis::Right) : EdgeMark{};
        marks.at(x, y, EdgeAxis::Down) = y < c1 ? markOf(x, y, EdgeAxis::Down) : EdgeMark{};
      }
    };
    markRow(c0);
    for (int y = c0; y < c1; ++y) {
      markRow(y + 1);
      joinMarks(marks, W, y, style, kind, found[std::size_t(band)]);
    }
  });
  const std::size_t first = out.size();
  for (const std::vector<InkSegment>& f : found) out.insert(out.end(), f.begin(), f.end());
  dropShortPieces(out, first);
}

}  // namespace

std::vector<InkSegment> findInkLines(const SurfaceImageView& view, const LineStyle& style, int threads) {
  if (auto e = lineStyleError(style, 1)) throw std::invalid_argument(*e);
  requireView(view);
  std::vector<InkSegment> out;
  if (view.width == 0 || view.height == 0) return out;
  if (style.silhouettes) {
    const auto silhouette = [&](int x, int y, EdgeAxis axis) {
      return silhouetteMark(view.at(x, y), axis == EdgeAxis::Right ? view.at(x + 1, y) : view.at(x, y + 1), axis);
    };
    findLines(view, style, InkLineKind::Silhouette, threads, silhouette, out);
  }
  if (style.suggestive)
    findLines(view, style, InkLineKind::Suggestive, threads, SuggestiveMarks(view, style.suggestiveThreshold, threads), out);
  return out;
}

void drawInkSegments(const std::vector<InkSegment>& segments, const StrokeColour& colour, const RgbaImageView& image) {
  drawInkSegments(segments, colour, std::vector<RgbaImageView>{image}, 1);
}

void drawInkSegments(const std::vector<InkSegment>& segments, const StrokeColour& colour,
                     const std::vector<RgbaImageView>& images, int threads) {
  if (segments.empty() || images.empty()) return;
  const int W = images[0].width, H = images[0].height;
  for (const RgbaImageView& image : images)
    if (image.width != W || image.height != H)
      throw std::invalid_argument("ink lines: images of " + std::to_string(W) + "x" + std::to_string(H) + " and " +
                                  std::to_string(image.width) + "x" + std::to_string(image.height));
  if (W <= 0 || H <= 0) return;
  const StrokeLevelStyle look;  // plain brush, no taper: a straight anti-aliased line
  // Each band of rows draws every segment that can reach it into its own rows: the coverage of a
  // pixel is the largest of the segments' there, whichever thread finds it and in whatever order.
  forEachRowBand(0, H, threads, [&](int, int y0, int y1) {
    detail::LevelCoverage coverage(W, H, y0, y1 - y0);
    for (const InkSegment& g : segments) {
      const double reach = 0.5 * g.width + 2.0;  // beyond the coverage's reach (stroke_raster.h)
      if (std::fmax(g.from.y, g.to.y) + reach < y0 || std::fmin(g.from.y, g.to.y) - reach > y1) continue;
      Stroke s;
      s.start = g.from;
      s.end = g.to;
      s.control = {0.5 * (g.from.x + g.to.x), 0.5 * (g.from.y + g.to.y)};
      s.width = float(g.width);
      coverage.add(s, look, 1.0, 0);
    }
    for (const RgbaImageView& image : images)
      coverage.blendInto(RgbaImageView{image.pixels + std::size_t(y0) * std::size_t(W) * 4, W, y1 - y0}, colour, false,
                         BackgroundView{});
  });
}

}  // namespace npr
