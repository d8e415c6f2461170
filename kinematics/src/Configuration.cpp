#include "cgrasp/kinematics/Configuration.h"

#include <cmath>

namespace cgrasp {

namespace {
double shortestAngle(double from, double to) {
  return std::remainder(to - from, 2.0 * M_PI);
}
}  // namespace

Configuration interpolate(const Configuration& from, const Configuration& to, double t) {
  Configuration q(from.sections());
  q.kappa = from.kappa + t * (to.kappa - from.kappa);
  q.length = from.length + t * (to.length - from.length);
  for (int i = 0; i < from.sections(); ++i) {
    q.phi[i] = std::remainder(from.phi[i] + t * shortestAngle(from.phi[i], to.phi[i]), 2.0 * M_PI);
  }
  return q;
}

}  // namespace cgrasp
