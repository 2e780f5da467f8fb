#include "eval/interval_ops.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace hfvox::eval {

using interval::hull;
using interval::kLibmUlps;
using interval::kPiUp;
using interval::ordered;
using interval::widen_ulps;
using tape::error_bit;
using tape::hf_round;
using tape::Instr;
using tape::kEps;
using tape::Op;

namespace {

constexpr double kInf = Interval::kInf;

// The empty interval, for hulls built piece by piece.
constexpr Interval kEmpty{kInf, -kInf};
inline bool empty(const Interval& a) { return a.lo > a.hi; }

Truth tri(bool yes, bool no) { return yes ? Truth::Yes : no ? Truth::No : Truth::Maybe; }

// Widens by c relative to each bound (plus the smallest normal, so that 0 moves too).
Interval widen_relative(const Interval& a, double c) {
  if (!std::isfinite(c)) return Interval::whole();
  return {a.lo - (std::fabs(a.lo) * c + DBL_MIN), a.hi + (std::fabs(a.hi) * c + DBL_MIN)};
}

// The pieces of an interval where |v| >= EPS (where divisions, powers and PowInt compute),
// and whether some v has |v| < EPS.
struct EpsPieces {
  Interval negative = kEmpty, positive = kEmpty;
  bool small = false;
};
EpsPieces eps_pieces(const Interval& a) {
  EpsPieces p;
  if (a.lo <= -kEps) p.negative = {a.lo, std::min(a.hi, -kEps)};
  if (a.hi >= kEps) p.positive = {std::max(a.lo, kEps), a.hi};
  p.small = a.lo < kEps && a.hi > -kEps;
  return p;
}

// The kernel's values at the ends of a piece on which the operation is monotone (either way).
Interval ends(PointKernel& k, Op op, const Interval& piece, int imm = 0) {
  const double x[2] = {piece.lo, piece.hi};
  double v[2];
  k.run(op, imm, 2, x, nullptr, nullptr, v);
  return ordered(v[0], v[1]);
}
Interval ends2(PointKernel& k, Op op, double a0, double b0, double a1, double b1) {
  const double a[2] = {a0, a1}, b[2] = {b0, b1};
  double v[2];
  k.run(op, 0, 2, a, b, nullptr, v);
  return ordered(v[0], v[1]);
}

// A function monotone on the whole interval, computed by SLEEF (faithful, not monotone).
Interval monotone_op(PointKernel& k, Op op, const Interval& a) { return widen_ulps(ends(k, op, a), kLibmUlps); }

Interval bound_division(const Interval& a, const Interval& b, std::uint32_t& may) {
  const EpsPieces p = eps_pieces(b);
  Interval r = kEmpty;
  if (!empty(p.positive)) r = hull(r, interval::divide(a, p.positive));
  if (!empty(p.negative)) r = hull(r, interval::divide(a, p.negative));
  if (p.small) {
    r = hull(r, 0.0);
    may |= error_bit(ErrorKind::DivisionByZero);
  }
  return r;
}

// a ^ k for a constant whole k: on each sign piece the repeated product is monotone in a
// (fl is monotone and odd), and so is its inverse; std::pow beyond |k| = 64 is only faithful.
Interval bound_pow_int(PointKernel& k, const Interval& a, int imm, std::uint32_t& may) {
  const EpsPieces p = eps_pieces(a);
  const int ulps = (imm > 64 || imm < -64) ? kLibmUlps : 0;
  Interval r = kEmpty;
  if (!empty(p.positive)) r = hull(r, widen_ulps(ends(k, Op::PowInt, p.positive, imm), ulps));
  if (!empty(p.negative)) r = hull(r, widen_ulps(ends(k, Op::PowInt, p.negative, imm), ulps));
  if (p.small) {
    r = hull(r, 0.0);
    if (imm <= 0) may |= error_bit(ErrorKind::PowDomain);  // 0^0 and 0^-k
  }
  return r;
}

// The relative error of exp(e log a) as computed (two faithful functions and a product):
// the error of log grows by the factor |e log a| through exp.
double exp_log_error(const Interval& base, const Interval& e) {
  const double l = std::max(std::fabs(std::log(base.lo)), std::fabs(std::log(base.hi)));
  return (e.magnitude() * l + 66.0) * 4.0 * DBL_EPSILON;  // 66: up to 64 products of int_power
}

Interval bound_pow(PointKernel& k, const Interval& a, const Interval& e, std::uint32_t& may) {
  const EpsPieces p = eps_pieces(a);
  Interval r = kEmpty;
  if (p.small) {
    r = hull(r, 0.0);
    if (!(e.lo > kEps)) may |= error_bit(ErrorKind::PowDomain);
  }
  if (e.is_point()) {
    const double ep = e.lo;
    if (ep - std::floor(ep) < kEps) {  // the integer branch, as PowInt
      const int ulps = std::fabs(ep) > 64 ? kLibmUlps : 0;
      for (const Interval& piece : {p.positive, p.negative})
        if (!empty(piece)) r = hull(r, widen_ulps(ends2(k, Op::Pow, piece.lo, ep, piece.hi, ep), ulps));
      return r;
    }
    if (!empty(p.positive))
      r = hull(r, widen_relative(ends2(k, Op::Pow, p.positive.lo, ep, p.positive.hi, ep), 2 * exp_log_error(p.positive, e)));
    if (!empty(p.negative)) {
      r = hull(r, 0.0);
      may |= error_bit(ErrorKind::PowDomain);
    }
    return r;
  }
  if (!empty(p.negative) || !e.finite()) {
    may |= error_bit(ErrorKind::PowDomain);
    return Interval::whole();
  }
  if (!empty(p.positive)) {
    // a^e = exp(e log a) for a > 0 is monotone in each of a and e: its extremes over the box are
    // at the corners, and every computed value (either branch) is within exp_log_error of it.
    const Interval& b = p.positive;
    const double xs[4] = {b.lo, b.lo, b.hi, b.hi}, es[4] = {e.lo, e.hi, e.lo, e.hi};
    double v[4];
    k.run(Op::Pow, 0, 4, xs, es, nullptr, v);
    Interval c = ordered(std::min(std::min(v[0], v[1]), std::min(v[2], v[3])), std::max(std::max(v[0], v[1]), std::max(v[2], v[3])));
    c = widen_relative(c, 2 * exp_log_error(b, e));
    r = hull(r, {std::max(c.lo, 0.0), c.hi});
  }
  return r;
}

// Union and intersection do not decrease in either operand; subtraction is the intersection
// with -b. Rounding of x + y ± sqrt(x² + y²) is absolute, on the scale of the operands.
Interval bound_r_function(PointKernel& k, Op op, const Interval& a, const Interval& b) {
  const bool sub = op == Op::Subtraction;
  Interval r = sub ? ends2(k, op, a.lo, b.hi, a.hi, b.lo) : ends2(k, op, a.lo, b.lo, a.hi, b.hi);
  if (a.is_point() && b.is_point()) return r;
  const double scale = a.magnitude() + b.magnitude();
  if (!std::isfinite(scale)) return Interval::whole();
  return interval::widen_by(r, 32 * DBL_EPSILON * scale);
}

// Whether [lo, hi] (widened by `margin`) holds phase + k * period for a whole k.
bool holds_phase(const Interval& a, double phase, double period, double margin) {
  const double kk = std::ceil((a.lo - margin - phase) / period);
  return phase + period * kk <= a.hi + margin;
}

Interval bound_tan(PointKernel& k, const Interval& a, std::uint32_t& may) {
  constexpr double half_pi = 1.5707963267948966, pi = 3.141592653589793;
  // Where the computed |cos| may be below EPS the kernel fails and gives 0; elsewhere
  // |tan| <= 1/|cos| < 1/EPS. An interval clear of every pole is one increasing branch.
  const double margin = 4 * kEps + 1e-12 * a.magnitude();
  // tan(+-inf) is NaN (found by fuzz_interval: an overflowed sum fed to tan)
  if (!a.finite()) return Interval::whole();
  if (a.width() >= pi || a.magnitude() > 1e9 || holds_phase(a, half_pi, pi, margin)) {
    may |= error_bit(ErrorKind::DivisionByZero);
    return {-1.001 / kEps, 1.001 / kEps};
  }
  return monotone_op(k, Op::Tan, a);
}

Interval bound_log(PointKernel& k, Op op, const Interval& a, std::uint32_t& may) {
  Interval r = kEmpty;
  if (a.hi > 0.0) r = monotone_op(k, op, {std::max(a.lo, DBL_TRUE_MIN), a.hi});
  if (!(a.lo > 0.0)) {
    r = hull(r, 0.0);
    may |= error_bit(ErrorKind::LogDomain);
  }
  return r;
}

Interval bound_asin_acos(PointKernel& k, Op op, const Interval& a, std::uint32_t& may) {
  Interval r = kEmpty;
  if (a.hi >= -1.0 && a.lo <= 1.0) {
    r = monotone_op(k, op, {std::max(a.lo, -1.0), std::min(a.hi, 1.0)});
    r = op == Op::Asin ? Interval{std::max(r.lo, -kPiUp / 2), std::min(r.hi, kPiUp / 2)}
                       : Interval{std::max(r.lo, 0.0), std::min(r.hi, kPiUp)};
  }
  if (a.lo < -1.0 || a.hi > 1.0) {
    r = hull(r, 0.0);
    may |= error_bit(ErrorKind::AsinAcosDomain);
  }
  return r;
}

Interval bound_cosh(PointKernel& k, const Interval& a) {
  if (a.lo >= 0.0 || a.hi <= 0.0) return monotone_op(k, Op::Cosh, a);
  const Interval e = monotone_op(k, Op::Cosh, {a.lo, a.lo});
  const Interval f = monotone_op(k, Op::Cosh, {a.hi, a.hi});
  return {interval::down_ulps(1.0, kLibmUlps), std::max(e.hi, f.hi)};
}

Interval bound_mod(PointKernel& k, const Interval& a, const Interval& b, std::uint32_t& may) {
  const Interval p{hf_round(a.lo), hf_round(a.hi)}, q{hf_round(b.lo), hf_round(b.hi)};
  const bool zero_divisor = q.lo <= 0.0 && q.hi >= 0.0;
  if (zero_divisor) may |= error_bit(ErrorKind::DivisionByZero);
  if (!p.finite()) return Interval::whole();  // fmod(inf, q) is NaN
  Interval r;
  if (p.is_point() && q.is_point()) {
    r = Interval::point(k.at(Op::Mod, a.lo, b.lo));
  } else {
    // fmod of whole numbers: the sign of p, |r| <= |p| and |r| <= |q| - 1.
    const double room = q.magnitude() - 1.0;
    r = {p.lo >= 0.0 ? 0.0 : std::max(p.lo, -room), p.hi <= 0.0 ? 0.0 : std::min(p.hi, room)};
  }
  return zero_divisor ? hull(r, 0.0) : r;
}

Interval bound_frac(const Interval& a) {
  if (a.finite() && std::trunc(a.lo) == std::trunc(a.hi)) {
    const double t = std::trunc(a.lo);
    return {a.lo - t, a.hi - t};
  }
  return {a.lo >= 0.0 ? 0.0 : -1.0, a.hi <= 0.0 ? 0.0 : 1.0};  // inf gives 0, inside
}

Interval bound_array_read(const Instr& in, const Interval* regs, const Interval& a, std::uint32_t& may) {
  const int size = static_cast<int>(in.list.size());
  const double lo = hf_round(a.lo), hi = hf_round(a.hi);
  Interval r = kEmpty;
  if (!(lo >= 1 && hi <= size)) {
    may |= error_bit(ErrorKind::IndexRange);
    r = hull(r, 0.0);
  }
  const double first = std::max(lo, 1.0), last = std::min(hi, static_cast<double>(size));
  for (double i = first; i <= last; i += 1.0) r = hull(r, regs[in.list[static_cast<int>(i) - 1]]);
  return r;
}

Truth index_fits(const Interval& a, int size) {
  const double lo = hf_round(a.lo), hi = hf_round(a.hi);
  return tri(lo >= 1 && hi <= size, hi < 1 || lo > size);
}

Interval bound_comparison(Op op, const Interval& a, const Interval& b) {
  switch (op) {
    case Op::Lt: return truth_interval(tri(a.hi < b.lo, a.lo >= b.hi));
    case Op::Gt: return truth_interval(tri(a.lo > b.hi, a.hi <= b.lo));
    case Op::Le: return truth_interval(tri(a.hi <= b.lo, a.lo > b.hi));
    case Op::Ge: return truth_interval(tri(a.lo >= b.hi, a.hi < b.lo));
    default: break;
  }
  // = and <> compare |a - b| with EPS, the difference as computed.
  const Interval d = a - b;
  const Truth near = tri(d.lo > -kEps && d.hi < kEps, d.lo >= kEps || d.hi <= -kEps);
  if (op == Op::Eq) return truth_interval(near);
  return truth_interval(near == Truth::Maybe ? near : near == Truth::Yes ? Truth::No : Truth::Yes);
}

Truth both(Truth x, Truth y) {
  if (x == Truth::No || y == Truth::No) return Truth::No;
  return (x == Truth::Yes && y == Truth::Yes) ? Truth::Yes : Truth::Maybe;
}
Truth negate(Truth x) { return x == Truth::Maybe ? x : x == Truth::Yes ? Truth::No : Truth::Yes; }

Interval bound_logic(Op op, const Interval& a, const Interval& b) {
  switch (op) {
    case Op::And: return truth_interval(both(condition_truth(a), condition_truth(b)));
    // or: 0 only when both are below EPS in magnitude (a NaN is not, so it counts as true)
    case Op::Or: return truth_interval(negate(both(negate(condition_truth(a)), negate(condition_truth(b)))));
    case Op::Not: return truth_interval(negate(condition_truth(a)));
    case Op::Truthy: return truth_interval(condition_truth(a));
    case Op::MaskAnd: return truth_interval(both(mask_truth(a), mask_truth(b)));
    case Op::MaskAndNot: return truth_interval(both(mask_truth(a), negate(mask_truth(b))));
    default: return Interval::whole();
  }
}

// Arithmetic and functions (not relations, logic, selection): a NaN operand gives NaN.
bool propagates_nan(Op op) {
  switch (op) {
    case Op::Lt: case Op::Gt: case Op::Le: case Op::Ge: case Op::Eq: case Op::Ne: case Op::And:
    case Op::Or: case Op::Not: case Op::Truthy: case Op::MaskAnd: case Op::MaskAndNot: case Op::Select:
    case Op::Sign: case Op::PickStore: case Op::ArrayRead: case Op::IndexCheck: case Op::Copy:
      return false;
    default:
      return true;
  }
}

}  // namespace

Truth condition_truth(const Interval& v) {
  // the kernels test |v| >= EPS; a NaN fails it
  return tri(v.lo >= kEps || v.hi <= -kEps, v.lo > -kEps && v.hi < kEps);
}

Truth mask_truth(const Interval& m) { return tri(m.lo > 0.0 || m.hi < 0.0, m.lo == 0.0 && m.hi == 0.0); }

Interval truth_interval(Truth t) {
  return t == Truth::Yes ? Interval{1.0, 1.0} : t == Truth::No ? Interval{0.0, 0.0} : Interval{0.0, 1.0};
}

Interval bound_operation(const Instr& in, const Interval* regs, PointKernel& k, std::uint32_t& may) {
  static const Interval none{};
  const Interval& a = in.a >= 0 ? regs[in.a] : none;
  const Interval& b = in.b >= 0 ? regs[in.b] : none;
  const Interval& c = in.c >= 0 ? regs[in.c] : none;
  Interval r;
  switch (in.op) {
    case Op::Copy: return a;
    case Op::Add: r = a + b; break;
    case Op::Sub: r = a - b; break;
    case Op::Mul: r = a * b; break;
    case Op::Neg: r = -a; break;
    case Op::Div: r = bound_division(a, b, may); break;
    case Op::Pow: r = bound_pow(k, a, b, may); break;
    case Op::PowInt: r = bound_pow_int(k, a, in.imm, may); break;
    case Op::Union: case Op::Intersection: case Op::Subtraction: r = bound_r_function(k, in.op, a, b); break;
    case Op::Lt: case Op::Gt: case Op::Le: case Op::Ge: case Op::Eq: case Op::Ne:
      return bound_comparison(in.op, a, b);
    case Op::And: case Op::Or: case Op::Not: case Op::Truthy: case Op::MaskAnd: case Op::MaskAndNot:
      return bound_logic(in.op, a, b);
    case Op::Select: {
      const Truth t = mask_truth(a);
      return t == Truth::Yes ? b : t == Truth::No ? c : hull(b, c);
    }
    case Op::Sqrt:
      r = a.hi >= 0.0 ? interval::sqrt_nonneg(a) : kEmpty;
      if (a.lo < 0.0) {
        r = hull(r, 0.0);
        may |= error_bit(ErrorKind::SqrtDomain);
      }
      break;
    case Op::Exp: r = interval::exp(a); break;
    case Op::Log: case Op::Log10: r = bound_log(k, in.op, a, may); break;
    case Op::Sin: r = interval::sin(a); break;
    case Op::Cos: r = interval::cos(a); break;
    case Op::Tan: r = bound_tan(k, a, may); break;
    case Op::Asin: case Op::Acos: r = bound_asin_acos(k, in.op, a, may); break;
    case Op::Atan: r = interval::atan(a); break;
    case Op::Atan2: r = interval::atan2(a, b); break;
    case Op::Abs: r = interval::abs(a); break;
    case Op::Sinh: r = monotone_op(k, Op::Sinh, a); break;
    case Op::Cosh: r = bound_cosh(k, a); break;
    case Op::Tanh: {
      const Interval t = monotone_op(k, Op::Tanh, a);
      const double one = interval::up_ulps(1.0, kLibmUlps);
      r = {std::max(t.lo, -one), std::min(t.hi, one)};
      break;
    }
    case Op::Sign: return {a.hi < 0.0 ? -1.0 : a.lo >= 0.0 ? 1.0 : -1.0, a.hi < 0.0 ? -1.0 : 1.0};
    case Op::Mod: r = bound_mod(k, a, b, may); break;
    case Op::Max: r = interval::max(a, b); break;
    case Op::Min: r = interval::min(a, b); break;
    case Op::Ceil: r = {std::ceil(a.lo), std::ceil(a.hi)}; break;
    case Op::Floor: r = {std::floor(a.lo), std::floor(a.hi)}; break;
    case Op::Int: r = {std::trunc(a.lo), std::trunc(a.hi)}; break;
    case Op::Frac: r = bound_frac(a); break;
    case Op::ArrayRead: return bound_array_read(in, regs, a, may);
    case Op::IndexCheck:
      if (index_fits(a, in.imm) != Truth::Yes) may |= error_bit(ErrorKind::IndexRange);
      return none;
    case Op::PickStore: {
      const double lo = hf_round(a.lo), hi = hf_round(a.hi);
      if (lo == in.imm && hi == in.imm) return b;
      if (in.imm < lo || in.imm > hi) return c;
      return hull(b, c);
    }
    default:  // library calls and control flow: the evaluator's
      return Interval::whole();
  }
  if (propagates_nan(in.op) && (a.is_whole() || b.is_whole() || (in.c >= 0 && c.is_whole())))
    return Interval::whole();
  return r;
}

}  // namespace hfvox::eval
