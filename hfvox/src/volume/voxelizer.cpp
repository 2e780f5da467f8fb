#include "volume/voxelizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hfvox::volume {

bool VoxelizeStats::any_error() const {
  for (auto c : errors)
    if (c) return true;
  return false;
}

namespace {

constexpr int kPointsPerCall = 4096;  // whole x rows, a few batches of the evaluator

// One worker's share of the statistics; merged at the end.
struct PartialStats {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  std::uint64_t count = 0, low = 0, high = 0;
  std::array<std::uint64_t, kErrorKindCount> errors{};
  std::array<std::uint64_t, kErrorKindCount> first_index{};  // valid where errors[k] > 0
};

std::string point_text(const std::array<double, 4>& p, bool has_time) {
  char buf[128];
  if (has_time)
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g) at time %.9g", p[0], p[1], p[2], p[3]);
  else
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", p[0], p[1], p[2]);
  return buf;
}

}  // namespace

StepLimitError::StepLimitError(const std::string& object, const std::array<double, 4>& p, bool has_time)
    : std::runtime_error("object '" + object + "': a loop ran past the step limit at " + point_text(p, has_time) +
                         "; sampling stopped and nothing was written (raise --max-steps if the model needs more)"),
      point(p) {}

VoxelizeStats voxelize(const Model& model, const VoxelizeJob& job, npr::Volume& out) {
  const SampleGrid& g = job.grid;
  const int nx = g.res[0], ny = g.res[1], nz = g.res[2];
  const int dim = model.info().x_dim;
  if (dim != 3 && dim != 4)
    throw std::invalid_argument("object '" + model.info().name + "' has x[" + std::to_string(dim) +
                                "]; a volume needs x[3], or x[4] with time as x[4]");
  if (out.nx() != nx || out.ny() != ny || out.nz() != nz)
    throw std::invalid_argument("voxelize: the volume's size differs from the grid's");
  const int outputs = model.output_count();
  const bool is_attr = job.quantity.kind == SampledQuantity::Kind::Attribute;
  const bool masked = is_attr && !job.quantity.everywhere;  // s[K] only where f >= 0
  // Which output row holds the value, which holds f for the mask.
  const int value_row = masked ? 1 : 0;
  if (outputs != (masked ? 2 : 1))
    throw std::invalid_argument("voxelize: the model was not compiled for " + job.quantity.describe());

  std::vector<double> xs(nx), ys(ny), zs(nz);
  for (int i = 0; i < nx; ++i) xs[i] = g.coordinate(0, i);
  for (int j = 0; j < ny; ++j) ys[j] = g.coordinate(1, j);
  for (int k = 0; k < nz; ++k) zs[k] = g.coordinate(2, k);
  const double lo = job.range.lo, inv_width = 1.0 / (job.range.hi - job.range.lo);

  std::atomic<int> next_slice{0}, slices_done{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable finished_cv;
  int running = 0;
  std::exception_ptr failure;
  std::vector<PartialStats> parts(std::max(1, job.threads));

  auto work = [&](PartialStats& st) {
    auto ev = model.make_evaluator();
    const int rows = std::max(1, std::min(ny, kPointsPerCall / nx));
    const size_t cap = size_t(rows) * nx;
    std::vector<double> coords(size_t(dim) * cap), values(size_t(outputs) * cap);
    std::vector<std::uint32_t> errs(cap);
    for (int k; !stop.load(std::memory_order_relaxed) && (k = next_slice.fetch_add(1)) < nz;) {
      for (int j0 = 0; j0 < ny; j0 += rows) {
        const int j1 = std::min(ny, j0 + rows);
        const int n = (j1 - j0) * nx;
        double* cx = coords.data();
        double* cy = cx + n;
        double* cz = cy + n;
        for (int j = j0; j < j1; ++j) {
          std::copy(xs.begin(), xs.end(), cx + size_t(j - j0) * nx);
          std::fill_n(cy + size_t(j - j0) * nx, nx, ys[j]);
        }
        std::fill_n(cz, n, zs[k]);
        if (dim == 4) std::fill_n(cz + n, n, job.time);
        ev->evaluate(coords.data(), n, values.data(), errs.data());
        constexpr std::uint32_t kStepLimitBit = 1u << static_cast<int>(ErrorKind::StepLimit);
        for (int p = 0; p < n; ++p)
          if (errs[p] & kStepLimitBit)
            throw StepLimitError(model.info().name, {xs[p % nx], ys[j0 + p / nx], zs[k], job.time}, dim == 4);

        const double* v = values.data() + size_t(value_row) * n;
        const double* f = values.data();
        const std::size_t base = out.index(0, j0, k);
        for (int p = 0; p < n; ++p) {
          double value = (masked && f[p] < 0.0) ? 0.0 : v[p];
          st.min = std::min(st.min, value);
          st.max = std::max(st.max, value);
          st.sum += value;
          double d = (value - lo) * inv_width;
          if (d < 0.0) {
            d = 0.0;
            ++st.low;
          } else if (d > 1.0) {
            d = 1.0;
            ++st.high;
          }
          out.setDensity(base + p, d);
          if (errs[p]) {
            for (int e = 0; e < kErrorKindCount; ++e) {
              if (!(errs[p] & (1u << e))) continue;
              if (st.errors[e]++ == 0 || base + p < st.first_index[e]) st.first_index[e] = base + p;
            }
          }
        }
        st.count += n;
      }
      slices_done.fetch_add(1, std::memory_order_relaxed);
    }
  };

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  running = static_cast<int>(parts.size());
  for (PartialStats& st : parts)
    pool.emplace_back([&, p = &st] {
      try {
        work(*p);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      --running;
      finished_cv.notify_all();
    });
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0) {
      finished_cv.wait_for(lock, std::chrono::milliseconds(100));
      if (job.progress && running > 0) {
        lock.unlock();
        job.progress(double(slices_done.load()) / nz);
        lock.lock();
      }
    }
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (job.progress) job.progress(1.0);

  VoxelizeStats s;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  double sum = 0.0;
  std::array<std::uint64_t, kErrorKindCount> first{};
  for (const PartialStats& st : parts) {
    s.voxels += st.count;
    s.min = std::min(s.min, st.min);
    s.max = std::max(s.max, st.max);
    sum += st.sum;
    s.clamped_low += st.low;
    s.clamped_high += st.high;
    for (int e = 0; e < kErrorKindCount; ++e) {
      if (!st.errors[e]) continue;
      if (s.errors[e] == 0 || st.first_index[e] < first[e]) first[e] = st.first_index[e];
      s.errors[e] += st.errors[e];
    }
  }
  s.mean = s.voxels ? sum / double(s.voxels) : 0.0;
  for (int e = 0; e < kErrorKindCount; ++e) {
    if (!s.errors[e]) continue;
    const std::uint64_t n = first[e];
    const int i = int(n % nx), j = int((n / nx) % ny), k = int(n / (std::uint64_t(nx) * ny));
    s.first_error[e] = {xs[i], ys[j], zs[k], job.time};
  }
  return s;
}

}  // namespace hfvox::volume
