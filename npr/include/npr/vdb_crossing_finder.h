// Threshold crossings in an OpenVDB float grid (vdb_volume.h), with the methods and guarantees
// of VolumeCrossingFinder (threshold_crossings.h): Exact walks the grid's cells with the same
// per-cell Bernstein search (the interpolant is the lookup's, so no level is missed and depths
// are within the tolerance), Sampled takes N midpoint samples of the lookup.
//
// Empty space is skipped with bounds taken from the tree's own nodes, computed once here: each
// block of 4 x 4 x 4 cells (an eighth of a leaf node's voxels, as the DF3 finder's blocks) gets
// the min and max of the leaf, tile or background values its cells' stencils read (its own
// region and, for trilinear and tricubic, the neighbouring blocks'), and coarser blocks of
// 4 x 4 x 4 blocks the max of theirs. The block grid covers the nodes' index box plus a margin
// of one block; beyond it every density is the background (clamped at 0), so the ray is clipped
// to it. A block grid that would have more than 2^22 blocks (a grid spread over a huge index
// range) uses blocks of 8, 16, ... cells instead. Memory: 8 bytes per block, 1/32 of the leaf
// voxels' 512 x 4 bytes.
#ifndef NPR_VDB_CROSSING_FINDER_H
#define NPR_VDB_CROSSING_FINDER_H

#include <memory>

#include "npr/threshold_crossings.h"
#include "npr/vdb_volume.h"

namespace npr {

class VdbCrossingFinder {
 public:
  // Builds the block bounds (one pass over the leaves and tiles). Throws std::invalid_argument
  // for a null volume (and std::bad_alloc); find() never throws.
  VdbCrossingFinder(std::shared_ptr<const VdbVolume> volume, Interpolation mode);
  ~VdbCrossingFinder();
  VdbCrossingFinder(const VdbCrossingFinder&) = delete;
  VdbCrossingFinder& operator=(const VdbCrossingFinder&) = delete;

  // The ray is in the grid's world space (where VdbVolume::density takes its points); the rest
  // as VolumeCrossingFinder::find. Safe from many threads at once.
  CrossingResult find(const Ray& ray, double t0, double t1, const double* thresholds, int count,
                      const CrossingOptions& options = {}) const noexcept;

  const VdbVolume& volume() const { return *volume_; }
  Interpolation interpolation() const { return mode_; }

  struct Impl;

 private:
  std::shared_ptr<const VdbVolume> volume_;
  Interpolation mode_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace npr

#endif
