// Argument samples for the soundness test of the inclusion functions (inclusion_soundness_test):
// for each library function, calls with sensible arguments (most from models/ and
// tests/hfvox/original/*.hf) and a few at the edges of its domain (a zero half-axis, a zero-length
// segment, a scale at EPS, ...). The test draws boxes around them. `varying` lists the arguments
// that play the point's part (x, xt, f1 and f2, t, ...): the boxes move those around most.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace hfvox::lib::testing {

struct Sample {
  std::vector<std::vector<double>> args;
  std::vector<int> varying = {0};
};

// Every function of the table must appear here (the soundness test checks it).
const std::map<std::string, std::vector<Sample>>& inclusion_samples();

}  // namespace hfvox::lib::testing
