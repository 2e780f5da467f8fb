#include "lib/batch_call.h"

#include <vector>

namespace hfvox::lib::detail {

void batch_per_point(Fn f, const BatchArg* args, int nargs, int n, double* out, BatchContext& ctx) {
  int total = 0;
  for (int k = 0; k < nargs; ++k) total += args[k].size;
  std::vector<double> values(static_cast<size_t>(total));
  std::vector<ArrayRef> refs(static_cast<size_t>(nargs));
  CallContext call(ctx.noise_tables());
  for (int i = 0; i < n; ++i) {
    double* v = values.data();
    for (int k = 0; k < nargs; ++k) {
      refs[k] = {v, args[k].size};
      for (int j = 0; j < args[k].size; ++j) *v++ = args[k].at(j, i);
    }
    call.clear();
    out[i] = f(refs.data(), nargs, call);
    if (call.raised()) ctx.raise(i, call.kind(), call.what());
  }
}

}  // namespace hfvox::lib::detail
