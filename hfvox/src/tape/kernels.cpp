#include "tape/kernels.h"

#include <emmintrin.h>
#include <sleef.h>

#include <cmath>
#include <limits>

namespace hfvox::tape {

double hf_round(double v) {
  double c = std::ceil(v);
  return (c - v > 0.5) ? c - 1 : c;
}

namespace {

// Two lanes at a time through SLEEF (max. 1 ulp error), on every lane including padding, so
// that a point's value never depends on where it sits in the batch.
template <class F>
inline void sleef1(F f, double* d, const double* a, int w) {
  for (int i = 0; i < w; i += 2) _mm_storeu_pd(d + i, f(_mm_loadu_pd(a + i)));
}
// sin, cos and tan: SLEEF picks its argument reduction for both lanes at once, and where one
// lane is huge (|x| >= 1e14, its slowest reduction) the other lane's result can change in its
// last bits. A pair with a lane that large is therefore computed one lane at a time (each lane
// paired with itself), so that the value depends on the point alone. kTrigPairedBelow is under
// SLEEF's bound with a margin; tests/hfvox/batch_test.cpp checks the property over random magnitudes.
constexpr double kTrigPairedBelow = 1e13;
template <class F>
inline void sleef_trig(F f, double* d, const double* a, int w) {
  for (int i = 0; i < w; i += 2) {
    if (std::fabs(a[i]) < kTrigPairedBelow && std::fabs(a[i + 1]) < kTrigPairedBelow) {
      _mm_storeu_pd(d + i, f(_mm_loadu_pd(a + i)));
      continue;
    }
    const double x0 = a[i], x1 = a[i + 1];
    d[i] = _mm_cvtsd_f64(f(_mm_set1_pd(x0)));
    d[i + 1] = _mm_cvtsd_f64(f(_mm_set1_pd(x1)));
  }
}
template <class F>
inline void sleef2(F f, double* d, const double* a, const double* b, int w) {
  for (int i = 0; i < w; i += 2) _mm_storeu_pd(d + i, f(_mm_loadu_pd(a + i), _mm_loadu_pd(b + i)));
}
inline void vsqrt(double* d, const double* a, int w) {
  for (int i = 0; i < w; i += 2) _mm_storeu_pd(d + i, _mm_sqrt_pd(_mm_loadu_pd(a + i)));
}

// sqrt(a² + b²) without overflow or underflow: the plain form where a² + b² is safely in
// range (then exactly the original's value), else scaled by max(|a|, |b|).
inline double safe_hypot(double a, double b) {
  double s = a * a + b * b;
  if (s > 1e-290 && s < 1e290) return std::sqrt(s);
  double m = std::fmax(std::fabs(a), std::fabs(b));
  if (!(m > 0)) return 0.0;
  if (std::isinf(m)) return m;
  double x = a / m, y = b / m;
  return m * std::sqrt(x * x + y * y);
}

// Real power, integer branch: |e| rounded, repeated multiplication (exactly as the original
// for small exponents; squaring for huge ones, where the original would loop for ages).
inline double int_power(double base, double e) {
  double n = hf_round(std::fabs(e));
  double v = 1.0;
  if (n <= 64) {
    for (int k = 0; k < static_cast<int>(n); ++k) v *= base;
  } else {
    v = std::pow(base, n);
  }
  return e < 0 ? 1.0 / v : v;
}

struct Lanes {
  const double* guard;
  std::uint32_t* err;
  bool active(int i) const { return guard == nullptr || guard[i] != 0.0; }
  void flag(int i, bool bad, ErrorKind k) const {
    if (bad && active(i)) err[i] |= error_bit(k);
  }
};

// Lanes a batch library call handles at once, and argument values it takes per point.
constexpr int kMaxBatchLanes = 256;
constexpr int kMaxBatchValues = 64;
static_assert(error_bit(ErrorKind::Model) == (1u << static_cast<unsigned>(ErrorKind::Model)),
              "lib::BatchContext sets the evaluator's error bits");

// A library call through the function's batch entry point (library.h): one call for every
// active lane below n. Constant arguments are passed once; the others as their registers when
// every lane is active, else compacted to the active lanes in scratch ((values + 1) * stride
// doubles). Returns false where the per-point loop must run instead.
bool run_batch_call(const Instr& in, double* regs, int stride, int w, int n, std::uint32_t* err, const Lanes& L,
                    lib::CallContext& ctx, double* scratch) {
  auto R = [&](int r) { return regs + static_cast<std::ptrdiff_t>(r) * stride; };
  const int nargs = static_cast<int>(in.lib_args.size());
  if (nargs > 32 || w > kMaxBatchLanes) return false;
  int values = 0;
  for (const LibArg& arg : in.lib_args) {
    if (arg.in_out) return false;
    if (!arg.is_constant) values += arg.size;
  }
  if (values > kMaxBatchValues) return false;

  int lanes[kMaxBatchLanes];
  int active = 0;
  for (int i = 0; i < n; ++i)
    if (L.active(i)) lanes[active++] = i;
  const bool compact = active < n;
  if (compact && scratch == nullptr) return false;

  double* d = R(in.dst);
  const double* ptrs[kMaxBatchValues];
  lib::BatchArg args[32];
  int v = 0;
  for (int k = 0; k < nargs; ++k) {
    const LibArg& arg = in.lib_args[k];
    args[k].size = arg.size;
    if (arg.is_constant) {
      args[k].uniform = arg.constant.data();
      continue;
    }
    args[k].lanes = ptrs + v;
    for (int j = 0; j < arg.size; ++j, ++v) {
      const double* r = R(in.list[arg.first + j]);
      if (!compact) {
        ptrs[v] = r;
        continue;
      }
      double* c = scratch + static_cast<std::ptrdiff_t>(v) * stride;
      for (int a = 0; a < active; ++a) c[a] = r[lanes[a]];
      ptrs[v] = c;
    }
  }
  if (!compact) {
    if (n > 0) {
      lib::BatchContext bctx(ctx.noise_tables(), err, ctx.steps);
      in.fn->batch(args, nargs, n, d, bctx);
      ctx.messages.merge(bctx.messages);
    }
    for (int i = n; i < w; ++i) d[i] = 0.0;
    return true;
  }
  double* out = scratch + static_cast<std::ptrdiff_t>(values) * stride;
  std::uint32_t errs[kMaxBatchLanes] = {};
  std::int64_t steps[kMaxBatchLanes];  // the active lanes' step counts, compacted as errs
  lib::StepBudget budget = ctx.steps;
  if (budget.count) {
    for (int a = 0; a < active; ++a) steps[a] = ctx.steps.count[lanes[a]];
    budget.count = steps;
  }
  if (active > 0) {
    lib::BatchContext bctx(ctx.noise_tables(), errs, budget);
    in.fn->batch(args, nargs, active, out, bctx);
    ctx.messages.merge(bctx.messages);
  }
  for (int i = 0; i < w; ++i) d[i] = 0.0;
  for (int a = 0; a < active; ++a) {
    d[lanes[a]] = out[a];
    err[lanes[a]] |= errs[a];
    if (budget.count) ctx.steps.count[lanes[a]] = steps[a];
  }
  return true;
}

// The operands of one instruction: its result's lanes, its operands' lanes, and the lanes
// where it counts (errors).
struct Operands {
  double* __restrict d;
  const double* a;
  const double* b;
  const double* c;
  Lanes lanes;
  int w;
};

void run_div(const Operands& o) {
  for (int i = 0; i < o.w; ++i) {
    bool bad = std::fabs(o.b[i]) < kEps;
    o.d[i] = bad ? 0.0 : o.a[i] / (bad ? 1.0 : o.b[i]);
  }
  for (int i = 0; i < o.w; ++i) o.lanes.flag(i, std::fabs(o.b[i]) < kEps, ErrorKind::DivisionByZero);
}

void run_pow(const Operands& o) {
  for (int i = 0; i < o.w; ++i) {
    double base = o.a[i], e = o.b[i];
    if (std::fabs(base) < kEps) {
      o.lanes.flag(i, !(e > kEps), ErrorKind::PowDomain);
      o.d[i] = 0.0;
    } else if (e - std::floor(e) < kEps) {
      o.d[i] = int_power(base, e);
    } else if (base < 0.0) {
      o.lanes.flag(i, true, ErrorKind::PowDomain);
      o.d[i] = 0.0;
    } else {
      o.d[i] = std::exp(e * std::log(base));
    }
  }
}

// Constant whole exponent `exponent` (its sign kept): |a| < EPS gives 0 as in the original.
void run_pow_int(const Operands& o, int exponent) {
  double* __restrict d = o.d;
  const double* a = o.a;
  const int w = o.w;
  int k = exponent < 0 ? -exponent : exponent;
  for (int i = 0; i < w; ++i) d[i] = 1.0;
  if (k <= 64) {
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < w; ++i) d[i] *= a[i];
  } else {
    for (int i = 0; i < w; ++i) d[i] = std::pow(a[i], static_cast<double>(k));
  }
  if (exponent < 0)
    for (int i = 0; i < w; ++i) d[i] = 1.0 / d[i];
  for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i]) < kEps ? 0.0 : d[i];
  if (exponent == 0)  // 0^0: the original's "zero value in negative or zero power"
    for (int i = 0; i < w; ++i) o.lanes.flag(i, std::fabs(a[i]) < kEps, ErrorKind::PowDomain);
  else if (exponent < 0)
    for (int i = 0; i < w; ++i) o.lanes.flag(i, std::fabs(a[i]) < kEps, ErrorKind::PowDomain);
}

// |, & and \ (alpha = 0).
void run_r_function(Op op, const Operands& o) {
  double* __restrict d = o.d;
  const double* a = o.a;
  const double* b = o.b;
  const int w = o.w;
  double sign = op == Op::Union ? 1.0 : -1.0;
  bool negate_b = op == Op::Subtraction;
  for (int i = 0; i < w; ++i) {
    double x = a[i], y = negate_b ? -b[i] : b[i];
    d[i] = x * x + y * y;  // the plain form; fixed below where it is out of the safe range
  }
  vsqrt(d, d, w);
  for (int i = 0; i < w; ++i) {
    double x = a[i], y = negate_b ? -b[i] : b[i];
    double s = x * x + y * y;
    double h = (s > 1e-290 && s < 1e290) ? d[i] : safe_hypot(x, y);
    // x + y ± h cancels when x + y and ±h have opposite signs; when |y| is below x's
    // rounding it gives 0, "on the surface" (1 & -1e-17), though the point is outside.
    // Where the original's form has lost more than half its digits (|result| < 1e-8 h)
    // the equal value 2xy / (x + y ∓ h) is used: it keeps the sign and the digits (the
    // larger argument is divided first: that ratio is about 1/2, nothing underflows).
    // Elsewhere the original's form, bit for bit.
    double direct = x + y + sign * h, other = x + y - sign * h;
    bool cancels = (sign > 0 ? x + y < 0 : x + y > 0) && std::fabs(direct) < 1e-8 * h;
    bool x_larger = std::fabs(x) >= std::fabs(y);
    double big = x_larger ? x : y, small = x_larger ? y : x;
    d[i] = cancels ? 2.0 * ((big / other) * small) : direct;
  }
}

void run_sqrt(const Operands& o) {
  for (int i = 0; i < o.w; ++i) o.d[i] = o.a[i] < 0.0 ? 0.0 : o.a[i];
  vsqrt(o.d, o.d, o.w);
  for (int i = 0; i < o.w; ++i) o.lanes.flag(i, o.a[i] < 0.0, ErrorKind::SqrtDomain);
}

// log and log10: 0 and an error where the argument is not positive.
void run_log(Op op, const Operands& o) {
  for (int i = 0; i < o.w; ++i) o.d[i] = o.a[i] > 0.0 ? o.a[i] : 1.0;
  if (op == Op::Log) sleef1(Sleef_logd2_u10, o.d, o.d, o.w);
  else sleef1(Sleef_log10d2_u10, o.d, o.d, o.w);
  for (int i = 0; i < o.w; ++i) {
    bool bad = !(o.a[i] > 0.0);
    if (bad) o.d[i] = 0.0;
    o.lanes.flag(i, bad, ErrorKind::LogDomain);
  }
}

// tan: 0 and a division by zero where |cos| < EPS.
void run_tan(const Operands& o) {
  for (int i = 0; i < o.w; i += 2) {
    double c[2], t[2];
    sleef_trig(Sleef_cosd2_u10, c, o.a + i, 2);
    sleef_trig(Sleef_tand2_u10, t, o.a + i, 2);
    for (int k = 0; k < 2; ++k) {
      const bool bad = std::fabs(c[k]) < kEps;
      o.lanes.flag(i + k, bad, ErrorKind::DivisionByZero);
      o.d[i + k] = bad ? 0.0 : t[k];
    }
  }
}

// asin and acos: 0 and an error outside [-1, 1].
void run_asin_acos(Op op, const Operands& o) {
  for (int i = 0; i < o.w; ++i) o.d[i] = std::fabs(o.a[i]) > 1.0 ? 0.0 : o.a[i];
  if (op == Op::Asin) sleef1(Sleef_asind2_u10, o.d, o.d, o.w);
  else sleef1(Sleef_acosd2_u10, o.d, o.d, o.w);
  for (int i = 0; i < o.w; ++i) {
    bool bad = !(std::fabs(o.a[i]) <= 1.0);
    if (bad) o.d[i] = 0.0;
    o.lanes.flag(i, bad, ErrorKind::AsinAcosDomain);
  }
}

void run_mod(const Operands& o) {
  for (int i = 0; i < o.w; ++i) {
    double p = hf_round(o.a[i]), q = hf_round(o.b[i]);
    bool bad = !(q != 0.0);
    o.d[i] = bad ? 0.0 : std::fmod(p, q);
    o.lanes.flag(i, bad, ErrorKind::DivisionByZero);
  }
}

// An array element at an index known only at run time: in.list holds the elements' registers.
void run_array_read(const Instr& in, const double* regs, int stride, const Operands& o) {
  const int size = static_cast<int>(in.list.size());
  for (int i = 0; i < o.w; ++i) {
    double k = hf_round(o.a[i]);
    bool bad = !(k >= 1 && k <= size);
    o.d[i] = bad ? 0.0 : regs[static_cast<std::ptrdiff_t>(in.list[static_cast<int>(k) - 1]) * stride + i];
    o.lanes.flag(i, bad, ErrorKind::IndexRange);
  }
}

void run_index_check(const Operands& o, int size) {
  for (int i = 0; i < o.w; ++i) {
    double k = hf_round(o.a[i]);
    o.lanes.flag(i, !(k >= 1 && k <= size), ErrorKind::IndexRange);
  }
}

// A library call, one call per point, its arguments gathered from the registers (constant
// arrays are passed as they are, without copying, unless the function modifies them).
void run_point_calls(const Instr& in, double* regs, int stride, int w, int n, std::uint32_t* err, const Lanes& L,
                     lib::CallContext& ctx, double* scratch) {
  auto R = [&](int r) { return regs + static_cast<std::ptrdiff_t>(r) * stride; };
  double* d = R(in.dst);
  const int nargs = static_cast<int>(in.lib_args.size());
  lib::ArrayRef refs[32];
  for (int i = 0; i < w; ++i) {
    if (i >= n || !L.active(i)) {
      d[i] = 0.0;
      for (int o : in.outs) R(o)[i] = 0.0;
      continue;
    }
    double* s = scratch;
    for (int k = 0; k < nargs; ++k) {
      const LibArg& arg = in.lib_args[k];
      if (arg.is_constant && !arg.in_out) {
        refs[k] = {const_cast<double*>(arg.constant.data()), arg.size};
        continue;
      }
      refs[k] = {s, arg.size};
      if (arg.is_constant) {
        for (int j = 0; j < arg.size; ++j) s[j] = arg.constant[j];
      } else {
        for (int j = 0; j < arg.size; ++j) s[j] = R(in.list[arg.first + j])[i];
      }
      s += arg.size;
    }
    ctx.clear();
    ctx.lane = i;
    double v = in.fn->fn(refs, nargs, ctx);
    if (ctx.raised()) err[i] |= error_bit(ctx.kind());
    d[i] = v;
    int o = 0;
    for (int k = 0; k < nargs; ++k) {
      const LibArg& arg = in.lib_args[k];
      if (!arg.in_out) continue;
      for (int j = 0; j < arg.size; ++j) R(in.outs[o++])[i] = refs[k].data[j];
    }
  }
}

void run_library_call(const Instr& in, double* regs, int stride, int w, int n, std::uint32_t* err, const Lanes& L,
                      lib::CallContext& ctx, double* scratch) {
  if (in.fn->batch && run_batch_call(in, regs, stride, w, n, err, L, ctx, scratch)) return;
  run_point_calls(in, regs, stride, w, n, err, L, ctx, scratch);
}

}  // namespace

void run_instruction(const Instr& in, double* regs, int stride, int w, int n, std::uint32_t* err,
                     lib::CallContext& ctx, double* scratch) {
  auto R = [&](int r) { return regs + static_cast<std::ptrdiff_t>(r) * stride; };
  const Operands o{in.dst >= 0 ? R(in.dst) : nullptr, in.a >= 0 ? R(in.a) : nullptr, in.b >= 0 ? R(in.b) : nullptr,
                   in.c >= 0 ? R(in.c) : nullptr, Lanes{in.guard >= 0 ? R(in.guard) : nullptr, err}, w};
  double* __restrict d = o.d;
  const double* a = o.a;
  const double* b = o.b;
  const double* c = o.c;

  switch (in.op) {
    case Op::Copy: for (int i = 0; i < w; ++i) d[i] = a[i]; break;
    case Op::Add: for (int i = 0; i < w; ++i) d[i] = a[i] + b[i]; break;
    case Op::Sub: for (int i = 0; i < w; ++i) d[i] = a[i] - b[i]; break;
    case Op::Mul: for (int i = 0; i < w; ++i) d[i] = a[i] * b[i]; break;
    case Op::Neg: for (int i = 0; i < w; ++i) d[i] = -a[i]; break;
    case Op::Div: run_div(o); break;
    case Op::Pow: run_pow(o); break;
    case Op::PowInt: run_pow_int(o, in.imm); break;
    case Op::Union: case Op::Intersection: case Op::Subtraction: run_r_function(in.op, o); break;
    case Op::Lt: for (int i = 0; i < w; ++i) d[i] = a[i] < b[i] ? 1.0 : 0.0; break;
    case Op::Gt: for (int i = 0; i < w; ++i) d[i] = a[i] > b[i] ? 1.0 : 0.0; break;
    case Op::Le: for (int i = 0; i < w; ++i) d[i] = a[i] <= b[i] ? 1.0 : 0.0; break;
    case Op::Ge: for (int i = 0; i < w; ++i) d[i] = a[i] >= b[i] ? 1.0 : 0.0; break;
    case Op::Eq: for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i] - b[i]) < kEps ? 1.0 : 0.0; break;
    case Op::Ne: for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i] - b[i]) >= kEps ? 1.0 : 0.0; break;
    case Op::And:
      for (int i = 0; i < w; ++i) d[i] = (std::fabs(a[i]) >= kEps && std::fabs(b[i]) >= kEps) ? 1.0 : 0.0;
      break;
    case Op::Or:
      for (int i = 0; i < w; ++i) d[i] = (std::fabs(a[i]) < kEps && std::fabs(b[i]) < kEps) ? 0.0 : 1.0;
      break;
    case Op::Not: for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i]) < kEps ? 1.0 : 0.0; break;
    case Op::Truthy: for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i]) >= kEps ? 1.0 : 0.0; break;
    case Op::MaskAnd: for (int i = 0; i < w; ++i) d[i] = (a[i] != 0.0 && b[i] != 0.0) ? 1.0 : 0.0; break;
    case Op::MaskAndNot: for (int i = 0; i < w; ++i) d[i] = (a[i] != 0.0 && b[i] == 0.0) ? 1.0 : 0.0; break;
    case Op::Select: for (int i = 0; i < w; ++i) d[i] = a[i] != 0.0 ? b[i] : c[i]; break;
    case Op::Sqrt: run_sqrt(o); break;
    case Op::Exp: sleef1(Sleef_expd2_u10, d, a, w); break;
    case Op::Log: case Op::Log10: run_log(in.op, o); break;
    case Op::Sin: sleef_trig(Sleef_sind2_u10, d, a, w); break;
    case Op::Cos: sleef_trig(Sleef_cosd2_u10, d, a, w); break;
    case Op::Tan: run_tan(o); break;
    case Op::Asin: case Op::Acos: run_asin_acos(in.op, o); break;
    case Op::Atan: sleef1(Sleef_atand2_u10, d, a, w); break;
    case Op::Atan2: sleef2(Sleef_atan2d2_u10, d, a, b, w); break;
    case Op::Abs: for (int i = 0; i < w; ++i) d[i] = std::fabs(a[i]); break;
    case Op::Sinh: sleef1(Sleef_sinhd2_u10, d, a, w); break;
    case Op::Cosh: sleef1(Sleef_coshd2_u10, d, a, w); break;
    case Op::Tanh: sleef1(Sleef_tanhd2_u10, d, a, w); break;
    case Op::Sign: for (int i = 0; i < w; ++i) d[i] = a[i] < 0.0 ? -1.0 : 1.0; break;
    case Op::Mod: run_mod(o); break;
    case Op::Max: for (int i = 0; i < w; ++i) d[i] = a[i] > b[i] ? a[i] : b[i]; break;
    case Op::Min: for (int i = 0; i < w; ++i) d[i] = a[i] < b[i] ? a[i] : b[i]; break;
    case Op::Ceil: for (int i = 0; i < w; ++i) d[i] = std::ceil(a[i]); break;
    case Op::Floor: for (int i = 0; i < w; ++i) d[i] = std::floor(a[i]); break;
    case Op::Int: for (int i = 0; i < w; ++i) d[i] = std::trunc(a[i]); break;
    case Op::Frac: for (int i = 0; i < w; ++i) d[i] = std::isinf(a[i]) ? 0.0 : a[i] - std::trunc(a[i]); break;
    case Op::ArrayRead: run_array_read(in, regs, stride, o); break;
    case Op::IndexCheck: run_index_check(o, in.imm); break;
    case Op::PickStore: for (int i = 0; i < w; ++i) d[i] = hf_round(a[i]) == in.imm ? b[i] : c[i]; break;
    case Op::LibCall: run_library_call(in, regs, stride, w, n, err, o.lanes, ctx, scratch); break;
    case Op::JumpIfNone: case Op::LoopCond: case Op::CarryUpdate: case Op::Jump: case Op::Label: case Op::Count:
      break;  // control flow: the evaluators run it
  }
}

}  // namespace hfvox::tape
