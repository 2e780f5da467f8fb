// What the steam.hf benchmarks (bench_interp, bench_voxelize) share: the grid size and the
// thesis's steam model compiled for the outputs a benchmark asks for.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "hfvox/hfvox.h"

namespace bench {

// N of the N^3 grid: HFVOX_BENCH_GRID, default 200 (the issues' grid).
inline int steam_grid_size() {
  const char* g = std::getenv("HFVOX_BENCH_GRID");
  const int n = g ? std::atoi(g) : 200;
  return n >= 2 ? n : 200;
}

// models/steam.hf (Mizota 2006, Figure 9), compiled for `outputs`.
inline hfvox::Model compile_steam(const hfvox::Outputs& outputs) {
  const std::string path = HFVOX_MODELS_DIR "/steam.hf";
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  hfvox::CompileOptions opt;
  opt.outputs = outputs;
  return hfvox::Model::compile(ss.str(), "steam.hf", opt);
}

}  // namespace bench
