#include "cgrasp/kinematics/Configuration.h"

#include <cmath>

namespace cgrasp {

namespace {
double shortestAngle(double from, double to) {
  return wrapAngle(to - from);
}
}  // namespace

Configuration interpolate(const Configuration& from, const Configuration& to, double t) {
  Configuration q(from.sections());
  q.kappa = from.kappa + t * (to.kappa - from.kappa);
  q.length = from.length + t * (to.length - from.length);
  for (int i = 0; i < from.sections(); ++i) {
    q.phi[i] = wrapAngle(from.phi[i] + t * shortestAngle(from.phi[i], to.phi[i]));
  }
  return q;
}

}  // namespace cgrasp
