#include "volume/voxel_sink.h"

namespace hfvox::volume {

void DenseVolumeSink::mark_written(const SampleBlock& b) {
  for (int k = b.lo[2]; k < b.hi[2]; ++k) written_planes_[std::size_t(k)].store(true, std::memory_order_relaxed);
}

void DenseVolumeSink::fill(int, const SampleBlock& b, double d) {
  // One stored value for the whole block: compute it once, copy its bits.
  npr::Volume one(1, 1, 1, volume_.format());
  one.setDensity(0, d);
  const std::uint32_t raw = one.raw(0);
  // Culled empty space in a new volume: its samples are +0 already. Not touching them also
  // leaves their memory unmapped (a page costs its zeroing when first written, and the file
  // writer skips the planes nothing was written into).
  if (raw == 0 && starts_zero_) return;
  mark_written(b);
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      const std::size_t row = volume_.index(b.lo[0], j, k);
      for (int i = 0; i < b.size(0); ++i) volume_.setRaw(row + i, raw);
    }
}

void DenseVolumeSink::store(int, const SampleBlock& b, const double* d) {
  mark_written(b);
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j) {
      const std::size_t row = volume_.index(b.lo[0], j, k);
      for (int i = 0; i < b.size(0); ++i) volume_.setDensity(row + i, *d++);
    }
}

}  // namespace hfvox::volume
