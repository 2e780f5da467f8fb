// Samples a compiled model on a grid into a volume, over several threads.
//
// The z slices are handed out one at a time to the worker threads (the model's cost varies
// through the volume, so a static split would leave a thread idle); each worker evaluates
// rows of a slice in batches through its own Evaluator and stores the mapped densities
// straight into the volume, so nothing is copied afterwards.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "hfvox/error_kind.h"
#include "hfvox/hfvox.h"
#include "npr/volume.h"
#include "volume/sample_grid.h"
#include "volume/sampled_quantity.h"

namespace hfvox::volume {

struct VoxelizeJob {
  SampleGrid grid;
  SampledQuantity quantity;  // the model must have been compiled with quantity.outputs()
  ValueRange range;
  double time = 0.0;  // x[4] of a 4-D object
  int threads = 1;
  // Called on the calling thread about ten times a second with the fraction done (0..1).
  std::function<void(double)> progress;
};

// What the values were before they were mapped and clamped, and what went wrong.
struct VoxelizeStats {
  std::uint64_t voxels = 0;
  double seconds = 0.0;
  double min = 0.0, max = 0.0, mean = 0.0;  // of the sampled values (0 outside f >= 0)
  std::uint64_t clamped_low = 0;   // values below range.lo (stored as 0)
  std::uint64_t clamped_high = 0;  // values above range.hi (stored as 1)
  std::array<std::uint64_t, kErrorKindCount> errors{};  // points per run-time error kind
  // Model-space point (x, y, z, time) of the first voxel, in file order, with each kind.
  std::array<std::array<double, 4>, kErrorKindCount> first_error{};

  bool any_error() const;
};

// A point whose loop ran past the model's step limit (CompileOptions::max_steps). Sampling stops
// there: a model that does not terminate at one voxel would spend the whole limit at each of
// millions of others, and the volume would be meaningless anyway.
class StepLimitError : public std::runtime_error {
 public:
  StepLimitError(const std::string& object, const std::array<double, 4>& point, bool has_time);
  std::array<double, 4> point;  // model-space (x, y, z, time)
};

// Fills `out` (which must have the grid's resolution; any sample type) and returns the
// statistics. Throws std::invalid_argument when the model's x dimension is not 3 or 4 or the
// volume's size differs from the grid, and StepLimitError at the first point (in whichever
// thread meets one first) whose loop ran past the step limit.
VoxelizeStats voxelize(const Model& model, const VoxelizeJob& job, npr::Volume& out);

}  // namespace hfvox::volume
