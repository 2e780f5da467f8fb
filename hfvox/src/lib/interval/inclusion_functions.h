// The inclusion functions of the library (library.h's IntervalFn), by HyperFun name. Internal
// to hfvox/src/lib: registry.cpp attaches them to the function table.
#pragma once

#include <string_view>

#include "lib/library.h"

namespace hfvox::lib::detail {

// The inclusion function of the library function `lower_name`, or nullptr when it has none
// (the interval evaluator then assumes any value and a possible error).
//
// Contract of each one: it bounds the function as fn computes it, before registry.cpp's
// saturation of non-finite results (the interval evaluator saturates intervals the same way):
// for every choice of argument values inside the argument intervals, the value fn returns lies
// in the returned interval, every in-out element's new value lies in its new interval, and every
// error kind fn raises is in ctx.may_raise_bits(). Rounding: fn's own computed values count, so
// a bound built from the mathematical function is widened by more than fn's rounding error.
IntervalFn interval_function(std::string_view lower_name);

}  // namespace hfvox::lib::detail
