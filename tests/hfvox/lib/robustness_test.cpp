// Every registered function, called with many random finite arguments of accepted sizes,
// returns a finite value and leaves its in/out arrays finite (issue 8: no NaN or Inf from any
// function for finite input), and none needs the registry's last-resort NaN guard.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "call.h"

namespace hfvox::lib::testing {
namespace {

// Sizes for the parameters that the function's size check accepts: x (first array) gets 3,
// the others are searched over a few lengths.
bool accepted_sizes(const Function& f, std::vector<int>* sizes) {
  const int n = static_cast<int>(f.params.size());
  std::vector<int> array_params;
  for (int i = 0; i < n; ++i)
    if (f.params[i].kind != ParamKind::Scalar) array_params.push_back(i);
  const int choices[] = {3, 1, 6, 9, 12, 30, 27, 18};
  const int nc = static_cast<int>(std::size(choices));
  long combos = 1;
  for (size_t k = 0; k < array_params.size(); ++k) combos *= nc;
  for (long c = 0; c < combos; ++c) {
    sizes->assign(n, 1);
    long code = c;
    for (int p : array_params) {
      (*sizes)[p] = choices[code % nc];
      code /= nc;
    }
    bool ok = true;
    for (int i = 0; i < n; ++i) ok = ok && (*sizes)[i] >= std::max(1, f.params[i].min_size);
    const int nargs = n - static_cast<int>(std::count_if(f.params.begin(), f.params.end(), [](const Param& p) { return p.optional; }));
    if (ok && (!f.check || f.check(sizes->data(), nargs) == nullptr)) {
      sizes->resize(nargs);
      return true;
    }
  }
  return false;
}

void sweep(double magnitude, bool expect_no_guard) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 9);
  auto value = [&]() {
    switch (pick(rng)) {
      case 0: return 0.0;
      case 1: return 1.0;
      case 2: return std::round(u(rng) * 4);  // small integers: indices, counts, degrees
      default: return u(rng) * magnitude;
    }
  };
  for (const Function& f : all_functions()) {
    std::vector<int> sizes;
    ASSERT_TRUE(accepted_sizes(f, &sizes)) << f.name << ": no accepted argument sizes found";
    for (int trial = 0; trial < 300; ++trial) {
      Call c(f.name);
      for (size_t i = 0; i < sizes.size(); ++i) {
        if (f.params[i].kind == ParamKind::Scalar) {
          c.scalar(value());
        } else {
          std::vector<double> a(sizes[i]);
          for (double& v : a) v = value();
          c.array(std::move(a));
        }
      }
      const double r = c.run();
      ASSERT_TRUE(std::isfinite(r)) << f.name << " trial " << trial;
      for (size_t i = 0; i < sizes.size(); ++i)
        for (double v : c.arg(static_cast<int>(i))) ASSERT_TRUE(std::isfinite(v)) << f.name << " argument " << i;
      if (expect_no_guard) {
        EXPECT_EQ(c.error().find("produced NaN"), std::string::npos) << f.name << " trial " << trial;
      }
    }
  }
}

TEST(EveryFunction, GivesFiniteResultsForModerateArgumentsWithoutTheNaNGuard) { sweep(10.0, true); }

TEST(EveryFunction, GivesFiniteResultsForHugeArguments) { sweep(1e300, false); }

TEST(EveryFunction, GivesFiniteResultsForTinyArguments) { sweep(1e-300, true); }

}  // namespace
}  // namespace hfvox::lib::testing
