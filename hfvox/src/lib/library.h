// The contract between the HyperFun standard library (hfSphere, hfConvCurve, hfA_Turbulence, ...)
// and the interpreter that calls it.
//
// A library function is called once per point with its arguments laid out contiguously: a
// scalar argument is an ArrayRef of size 1, an array argument points at that point's copy of
// the array. Functions that the original library documents as modifying an argument in place
// (the transformations hfShift3D, hfRotate3DX, ..., and the attribute setters hfA_*) declare
// that parameter ParamKind::ArrayInOut; the evaluator copies it back after the call.
//
// The library is pure: no globals, no I/O. Everything a function needs beyond its arguments
// (noise tables, error sink) comes through CallContext.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "hfvox/error_kind.h"

namespace hfvox::lib {

class NoiseTables;  // lib/noise.h

enum class ParamKind : std::uint8_t {
  Scalar,      // a real value
  Array,       // an array read by the function
  ArrayInOut,  // an array the function modifies in place (transformations, attribute setters)
};

struct Param {
  ParamKind kind;
  int min_size = 0;       // arrays: smallest accepted length (0: any); scalars: ignored
  bool optional = false;  // may be omitted; only trailing parameters may be optional
};

struct ArrayRef {
  double* data;
  int size;
};

// Where a library function reports a problem at one point. The evaluator counts errors per kind
// and remembers the first point where each happened; the function still returns a finite value.
class CallContext {
 public:
  explicit CallContext(const NoiseTables* noise) : noise_(noise) {}
  const NoiseTables& noise() const { return *noise_; }
  // `what` must be a string literal (static storage): e.g. "hfConvCurve: zero-length segment".
  void raise(ErrorKind kind, const char* what) {
    if (!raised_) {
      raised_ = true;
      kind_ = kind;
      what_ = what;
    }
  }
  bool raised() const { return raised_; }
  ErrorKind kind() const { return kind_; }
  const char* what() const { return what_; }
  void clear() { raised_ = false; }

 private:
  const NoiseTables* noise_;
  bool raised_ = false;
  ErrorKind kind_ = ErrorKind::Model;
  const char* what_ = "";
};

// args has exactly as many entries as the call has arguments (optional ones omitted at the end).
using Fn = double (*)(const ArrayRef* args, int nargs, CallContext& ctx);

// Checks the array sizes of a call before evaluation (sizes[i] is 1 for scalars). Returns
// nullptr when they fit, else a message such as "vect must hold 3 values per vertex".
using SizeCheck = const char* (*)(const int* sizes, int nargs);

struct Function {
  std::string_view name;  // lower case, as HyperFun names are case-insensitive
  std::vector<Param> params;
  Fn fn;
  SizeCheck check = nullptr;
};

// Every function of the standard and attribute libraries.
const std::vector<Function>& all_functions();

// nullptr when there is no such function; `lower_name` must already be lower case.
const Function* find_function(std::string_view lower_name);

}  // namespace hfvox::lib
