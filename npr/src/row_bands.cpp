// Rows of a frame pass split among threads (see row_bands.h).
#include "npr/row_bands.h"

#include <algorithm>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace npr {

int rowBandCount(int rows, int threads) { return rows <= 0 ? 0 : std::clamp(threads, 1, rows); }

void forEachRowBand(int first, int last, int threads, const std::function<void(int, int, int)>& band) {
  const int rows = last - first, bands = rowBandCount(rows, threads);
  if (bands == 0) return;
  if (bands == 1) {
    band(0, first, last);
    return;
  }
  auto edge = [&](int b) { return first + int((long long)rows * b / bands); };
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(bands));
  auto run = [&](int b) {
    try {
      band(b, edge(b), edge(b + 1));
    } catch (...) {
      errors[std::size_t(b)] = std::current_exception();
    }
  };
  std::vector<std::thread> others;
  int started = 1;
  try {
    for (; started < bands; ++started) others.emplace_back(run, started);
  } catch (const std::system_error&) {
    // no more threads to be had: the calling thread runs the bands left
  }
  for (int b = started; b < bands; ++b) run(b);
  run(0);
  for (std::thread& t : others) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace npr
