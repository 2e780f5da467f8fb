#include "volume/voxel_sink.h"

namespace hfvox::volume {

void DenseVolumeSink::fill(int, const SampleBlock& b, double d) {
  // One stored value for the whole block: compute it once, copy its bits.
  npr::Volume one(1, 1, 1, volume_.format());
  one.setDensity(0, d);
  const std::uint32_t raw = one.raw(0);
  // Culled empty space in a new volume: the samples are +0 already, but their memory may not
  // exist yet (the kernel zeroes a page when it is first touched). The first sample of each row
  // is written all the same, so that this worker pays for zeroing its share instead of the file
  // writer paying for all of it, serially.
  const int width = raw == 0 && starts_zero_ ? 1 : b.size(0);
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      const std::size_t row = volume_.index(b.lo[0], j, k);
      for (int i = 0; i < width; ++i) volume_.setRaw(row + i, raw);
    }
}

void DenseVolumeSink::store(int, const SampleBlock& b, const double* d) {
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      const std::size_t row = volume_.index(b.lo[0], j, k);
      for (int i = 0; i < b.size(0); ++i) volume_.setDensity(row + i, *d++);
    }
}

}  // namespace hfvox::volume
