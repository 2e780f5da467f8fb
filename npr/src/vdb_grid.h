// What a VdbVolume holds, and its lookup in index space (internal to npr: the only place besides
// the .cpp files that sees OpenVDB's types).
#ifndef NPR_SRC_VDB_GRID_H
#define NPR_SRC_VDB_GRID_H

#include <openvdb/openvdb.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "axis_grid.h"
#include "npr/vdb_volume.h"
#include "stencil_weights.h"

namespace npr {

struct VdbVolume::Impl {
  openvdb::FloatGrid::ConstPtr grid;
  std::string fileName, gridName;
  double background = 0, maxValue = 0;
  // Index box of every leaf node and of every tile whose value is not the background: outside
  // it each voxel has the background value. Empty when the grid holds nothing else.
  openvdb::CoordBBox nodeBox;

  Vec3 toIndex(const Vec3& world) const {
    const openvdb::Vec3d i = grid->transform().worldToIndex(openvdb::Vec3d(world.x, world.y, world.z));
    return {i[0], i[1], i[2]};
  }
  const openvdb::FloatTree& tree() const { return grid->tree(); }
};

// One per thread or per ray: OpenVDB's accessors cache the path to the last node and are not
// thread-safe; this kind does not register with the tree (the tree never changes once read),
// so making one costs a few pointer stores.
using VdbAccessor = openvdb::tree::ValueAccessor<const openvdb::FloatTree, false>;

// The density at a point x of index space (vdb_volume.h). In a cell-coordinate u = x + 1/2
// (nearest) or u = x (trilinear, tricubic), cell c = floor(u) uses samples c + stencil offset.
inline double vdbDensityAtIndex(VdbAccessor& acc, Interpolation mode, const Vec3& x) {
  // Cells far beyond OpenVDB's 32-bit index space hold only background samples there.
  constexpr double kFar = 2147483000.0;
  const int m = detail::stencilSize(mode);
  const double shift = mode == Interpolation::Nearest ? -0.5 : 0.0;
  int first[3];
  double w[3][4];
  for (int a = 0; a < 3; ++a) {
    const double u = x[a] - shift;
    if (!std::isfinite(u)) return 0.0;
    const double c = std::clamp(std::floor(u), -kFar, kFar);
    first[a] = int(c) + detail::stencilOffset(mode, 0);
    detail::stencilWeights(mode, std::clamp(u - c, 0.0, 1.0), w[a]);
  }
  const double d = detail::stencilSum(m, w, [&](int i, int j, int k) {
    return double(acc.getValue(openvdb::Coord(first[0] + i, first[1] + j, first[2] + k)));
  });
  return d < 0.0 ? 0.0 : d;
}

}  // namespace npr

#endif
