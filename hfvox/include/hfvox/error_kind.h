// The kinds of run-time error that the evaluator counts, as the original HyperFun tools report
// them. A point that hits one gets a finite value and an error flag, never a silent NaN or Inf.
#pragma once

#include <cstdint>

namespace hfvox {

enum class ErrorKind : std::uint8_t {
  DivisionByZero,   // |divisor| < EPS (1e-6, the original's EPS)
  LogDomain,        // log or logd of a non-positive value
  SqrtDomain,       // sqrt of a negative value
  AsinAcosDomain,   // asin/acos argument outside [-1, 1]
  PowDomain,        // negative base to a non-integer power
  IndexRange,       // array index out of range (when not known at compile time)
  StepLimit,        // --max-steps exceeded (runaway loop)
  Model,            // a library function rejected its input (e.g. zero-length segment)
  Overflow,         // an output came out infinite or NaN (e.g. exp(1000)); it is clamped
  Count
};

constexpr int kErrorKindCount = static_cast<int>(ErrorKind::Count);

inline const char* error_kind_name(ErrorKind k) {
  switch (k) {
    case ErrorKind::DivisionByZero: return "division-by-zero";
    case ErrorKind::LogDomain: return "log-domain";
    case ErrorKind::SqrtDomain: return "sqrt-domain";
    case ErrorKind::AsinAcosDomain: return "asin-acos-domain";
    case ErrorKind::PowDomain: return "pow-domain";
    case ErrorKind::IndexRange: return "index-range";
    case ErrorKind::StepLimit: return "step-limit";
    case ErrorKind::Model: return "model";
    case ErrorKind::Overflow: return "overflow";
    case ErrorKind::Count: break;
  }
  return "unknown";
}

}  // namespace hfvox
