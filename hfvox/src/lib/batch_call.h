// Helpers for the library's batch entry points (library.h's BatchFn). Internal to hfvox/src/lib.
#pragma once

#include "lib/library.h"

namespace hfvox::lib::detail {

// Runs the per-point entry point f at each of the n points of a batch call: the fallback of a
// batch function for arguments its vector kernel does not handle (e.g. a skeleton that differs
// from point to point). Errors f raises at point i go to ctx.raise(i, ...).
void batch_per_point(Fn f, const BatchArg* args, int nargs, int n, double* out, BatchContext& ctx);

}  // namespace hfvox::lib::detail
