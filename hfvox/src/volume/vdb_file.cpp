#include "volume/vdb_file.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "volume/atomic_output.h"

namespace hfvox::volume {
namespace {

void init_vdb() {
  static const bool done = [] {
    openvdb::initialize();
    return true;
  }();
  (void)done;
}

}  // namespace

void write_vdb_file(const std::string& path, const npr::Volume& volume, const SampleGrid& grid,
                    const std::string& description) {
  init_vdb();
  if (grid.centring != SampleCentring::Voxel || volume.nx() != grid.res[0] || volume.ny() != grid.res[1] ||
      volume.nz() != grid.res[2])
    throw std::invalid_argument(path + ": the VDB grid needs a voxel-centred grid of the volume's size");
  std::vector<float> dense(volume.sampleCount());
  for (std::size_t n = 0; n < dense.size(); ++n) dense[n] = float(volume.density(n));
  // npr's layout is x fastest, which openvdb calls LayoutXYZ.
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(volume.nx() - 1, volume.ny() - 1, volume.nz() - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> view(bbox, dense.data());
  openvdb::FloatGrid::Ptr g = openvdb::FloatGrid::create(0.0f);
  openvdb::tools::copyFromDense(view, *g, 0.0f);  // zeros stay inactive background
  g->setName("density");
  g->setGridClass(openvdb::GRID_FOG_VOLUME);
  const Box3& b = grid.box;
  const openvdb::Vec3d size((b.hi[0] - b.lo[0]) / grid.res[0], (b.hi[1] - b.lo[1]) / grid.res[1],
                            (b.hi[2] - b.lo[2]) / grid.res[2]);
  openvdb::math::Transform::Ptr xf = openvdb::math::Transform::createLinearTransform(1.0);
  xf->postScale(size);
  xf->postTranslate(openvdb::Vec3d(b.lo[0], b.lo[1], b.lo[2]) + 0.5 * size);
  g->setTransform(xf);
  g->insertMeta("description", openvdb::StringMetadata(description));
  dense.clear();
  dense.shrink_to_fit();

  write_atomically(path, [&](const std::string& tmp) {
    try {
      openvdb::io::File file(tmp);
      file.write({g});
      file.close();
    } catch (const openvdb::Exception& e) {
      throw std::runtime_error(path + ": cannot write the VDB file: " + e.what());
    }
  });
}

bool looks_like_vdb(const void* data, std::size_t size) {
  if (size < 8) return false;
  std::int64_t magic = 0;
  std::memcpy(&magic, data, 8);  // OpenVDB writes its 64-bit magic in native (little) byte order
  return magic == openvdb::OPENVDB_MAGIC;
}

std::vector<VdbGridSummary> read_vdb_summary(const std::string& path) {
  init_vdb();
  std::vector<VdbGridSummary> out;
  try {
    openvdb::io::File file(path);
    file.open();
    openvdb::GridPtrVecPtr grids = file.getGrids();
    file.close();
    for (const openvdb::GridBase::Ptr& base : *grids) {
      VdbGridSummary s;
      s.name = base->getName();
      s.type = base->type();
      s.grid_class = openvdb::GridBase::gridClassToString(base->getGridClass());
      const openvdb::Vec3d vs = base->voxelSize();
      s.voxel_size = {vs[0], vs[1], vs[2]};
      const openvdb::Vec3d c0 = base->indexToWorld(openvdb::Vec3d(0, 0, 0));
      s.first_voxel_centre = {c0[0], c0[1], c0[2]};
      s.active_voxels = base->activeVoxelCount();
      const openvdb::CoordBBox bb = base->evalActiveVoxelBoundingBox();
      s.index_min = {bb.min()[0], bb.min()[1], bb.min()[2]};
      s.index_max = {bb.max()[0], bb.max()[1], bb.max()[2]};
      if (auto fg = openvdb::gridPtrCast<openvdb::FloatGrid>(base)) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
        for (auto it = fg->cbeginValueOn(); it; ++it) {
          if (it.isVoxelValue()) {
            const double v = *it;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            sum += v;
          } else {  // an active tile: its value for all its voxels
            const double v = *it;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            sum += v * double(it.getVoxelCount());
          }
        }
        if (s.active_voxels) {
          s.min = lo;
          s.max = hi;
          s.mean = sum / double(s.active_voxels);
        }
      }
      out.push_back(s);
    }
  } catch (const openvdb::Exception& e) {
    throw std::runtime_error(path + ": not a readable VDB file: " + e.what());
  }
  return out;
}

npr::Volume read_vdb_dense(const std::string& path, const std::string& grid_name, int nx, int ny, int nz) {
  init_vdb();
  try {
    openvdb::io::File file(path);
    file.open();
    openvdb::GridBase::Ptr base = file.readGrid(grid_name);
    file.close();
    auto g = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
    if (!g) throw std::runtime_error(path + ": grid '" + grid_name + "' is not a float grid");
    npr::Df3Format f;
    f.kind = npr::Df3Kind::Extended;
    f.type = npr::SampleType::Float32;
    npr::Volume v(nx, ny, nz, f);
    auto acc = g->getConstAccessor();
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) v.setFloat(v.index(i, j, k), acc.getValue(openvdb::Coord(i, j, k)));
    return v;
  } catch (const openvdb::Exception& e) {
    throw std::runtime_error(path + ": cannot read grid '" + grid_name + "': " + e.what());
  }
}

}  // namespace hfvox::volume
