// Any density source d(p) the crossing finder can search when it is not a voxel file
// (POV-Ray's other density patterns, analytic test fields).
#ifndef NPR_DENSITY_FUNCTION_H
#define NPR_DENSITY_FUNCTION_H

#include <limits>

#include "npr/vec3.h"

namespace npr {

class DensityFunction {
 public:
  virtual ~DensityFunction() = default;
  // Density at p (in the same space as the rays given to the finder). Must be deterministic
  // and safe to call from several threads at once.
  virtual double operator()(const Vec3& p) const = 0;
  // An upper bound L on |d(p) - d(q)| / |p - q| if one is known, else +infinity. With a finite
  // L the finder guarantees that no level is missed (see findFunctionCrossings).
  virtual double lipschitzBound() const { return std::numeric_limits<double>::infinity(); }
};

}  // namespace npr

#endif
