// The largest density near a depth of a ray, cheaply: for the steepest pixels of `edges smooth`
// (npr_threshold), whose maximum density the search left as a lower bound (see
// CrossingOptions::maxWindow). An estimate, not a search: it finds the peak of a density that
// is smooth over the few samples it takes.
#ifndef NPR_LOCAL_MAXIMUM_H
#define NPR_LOCAL_MAXIMUM_H

#include "npr/density_function.h"
#include "npr/vec3.h"

namespace npr {

struct LocalMaximum {
  double depth = 0, density = 0;
};

// The density d(t) is known at t (d0); it is sampled at t - h, t - h/2, t + h/2, t + h (kept
// inside [t0, t1]); the parabola through the highest sample and its two neighbours gives a
// vertex, looked up too. Returns the highest of all these points (at least (t, d0)).
LocalMaximum maximumNear(const DensityFunction& f, const Ray& ray, double t, double d0, double h, double t0,
                         double t1);

}  // namespace npr

#endif
