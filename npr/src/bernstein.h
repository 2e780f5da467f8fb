// Polynomials on [0,1] in Bernstein form, b(s) = sum_i b_i C(n,i) s^i (1-s)^(n-i), used to
// bound and root-find the density along a ray inside one cell (internal to npr).
// Facts used: b(0) = b_0, b(1) = b_n; min_i b_i <= b(s) <= max_i b_i on [0,1] (convex hull);
// de Casteljau at s = 1/2 gives the coefficients of the two halves exactly up to rounding.
#ifndef NPR_SRC_BERNSTEIN_H
#define NPR_SRC_BERNSTEIN_H

namespace npr {
namespace detail {

constexpr int kMaxBernsteinDegree = 9;

struct Bernstein {
  int degree = 0;
  double b[kMaxBernsteinDegree + 1];

  double maxCoefficient() const {
    double m = b[0];
    for (int i = 1; i <= degree; ++i) m = b[i] > m ? b[i] : m;
    return m;
  }
  double first() const { return b[0]; }
  double last() const { return b[degree]; }

  // Splits at s into the parts on [0,s] (left) and [s,1] (right), both reparametrised to [0,1].
  void split(double s, Bernstein& left, Bernstein& right) const {
    double w[kMaxBernsteinDegree + 1];
    for (int i = 0; i <= degree; ++i) w[i] = b[i];
    left.degree = right.degree = degree;
    for (int r = 0; r <= degree; ++r) {
      left.b[r] = w[0];
      right.b[degree - r] = w[degree - r];
      for (int i = 0; i < degree - r; ++i) w[i] = w[i] + s * (w[i + 1] - w[i]);
    }
  }
  // The value at s (de Casteljau, stable for s in [0,1]).
  double eval(double s) const {
    double w[kMaxBernsteinDegree + 1];
    for (int i = 0; i <= degree; ++i) w[i] = b[i];
    for (int r = degree; r > 0; --r)
      for (int i = 0; i < r; ++i) w[i] = w[i] + s * (w[i + 1] - w[i]);
    return w[0];
  }
};

// The smallest s in [0,1] where the polynomial reaches `level` (b(s) >= level), found by
// halving the intervals whose hull may reach it, leftmost first.
//   bracketWidth: an interval narrower than this whose right end reaches `level` ends the
//                 search with the linear estimate of the crossing inside it;
//   tangentWidth: an interval narrower than this whose hull still reaches `level` (but
//                 neither end does) is a tangency within rounding: reported at its middle.
// Returns -1 when the polynomial stays below `level` on [0,1].
inline double firstReach(const Bernstein& p, double level, double bracketWidth,
                         double tangentWidth) {
  if (p.maxCoefficient() < level) return -1;
  if (p.first() >= level) return 0;
  struct Item {
    Bernstein poly;
    double lo, hi;
  };
  Item stack[128];
  int top = 0;
  stack[top++] = {p, 0.0, 1.0};
  int budget = 1 << 14;  // halvings; exhausted only by pathological near-plateaus
  while (top > 0) {
    const Item it = stack[--top];
    if (it.poly.maxCoefficient() < level) continue;
    if (it.poly.first() >= level) return it.lo;
    const double w = it.hi - it.lo;
    const double c0 = it.poly.first(), cn = it.poly.last();
    if (cn >= level && (w <= bracketWidth || top + 2 >= 128 || budget <= 0)) {
      double s = it.lo + w * (level - c0) / (cn - c0);
      return s < it.lo ? it.lo : (s > it.hi ? it.hi : s);
    }
    if (w <= tangentWidth || top + 2 >= 128 || budget <= 0) return it.lo + 0.5 * w;
    --budget;
    Item left, right;
    it.poly.split(0.5, left.poly, right.poly);
    const double mid = it.lo + 0.5 * w;
    left.lo = it.lo;
    left.hi = mid;
    right.lo = mid;
    right.hi = it.hi;
    stack[top++] = right;
    stack[top++] = left;
  }
  return -1;
}

// The maximum of the polynomial on [0,1] to within `tolerance` (branch and bound on hulls);
// `at`, when given, receives an s where the value returned is attained (to the tolerance).
inline double maxValue(const Bernstein& p, double tolerance, double* at = nullptr) {
  double best = p.first() > p.last() ? p.first() : p.last();
  double where = p.first() > p.last() ? 0.0 : 1.0;
  if (p.maxCoefficient() <= best + tolerance) {
    if (at) *at = where;
    return best;
  }
  struct Item {
    Bernstein poly;
    double lo, hi;
  };
  Item stack[128];
  int top = 0;
  stack[top++] = {p, 0.0, 1.0};
  int budget = 1 << 12;
  while (top > 0) {
    const Item it = stack[--top];
    const double hull = it.poly.maxCoefficient();
    if (hull <= best + tolerance) continue;
    const double mid = it.poly.eval(0.5);
    if (mid > best) {
      best = mid;
      where = 0.5 * (it.lo + it.hi);
    }
    if (top + 2 >= 128 || --budget <= 0) {
      if (hull > best) {  // give the (upper) bound rather than loop on
        best = hull;
        where = 0.5 * (it.lo + it.hi);
      }
      continue;
    }
    Item l, r;
    it.poly.split(0.5, l.poly, r.poly);
    const double m = 0.5 * (it.lo + it.hi);
    l.lo = it.lo;
    l.hi = m;
    r.lo = m;
    r.hi = it.hi;
    stack[top++] = r;
    stack[top++] = l;
  }
  if (at) *at = where;
  return best;
}

}  // namespace detail
}  // namespace npr

#endif
