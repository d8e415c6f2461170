#include "cgrasp/planners/PreGrasp.h"

namespace cgrasp {

bool makePreGrasp(const ContinuumStateSpace& space, const ompl::base::State* grasp, double curl,
                  double retract, ompl::base::State* out) {
  space.copyState(out, grasp);
  const int distal = space.sectionCount() - 1;
  space.setKappa(out, distal, curl * space.kappa(grasp, distal));
  const double s = space.length(grasp, distal), s_min = space.arm().section(distal).length.min;
  space.setLength(out, distal, s_min + (1.0 - retract) * (s - s_min));  // exactly s_min at 1
  space.enforceBounds(out);  // a range that excludes the relaxed value stops short of it
  return space.distance(out, grasp) > 0.0;
}

void makeTuck(const ContinuumStateSpace& space, const ompl::base::State* proximal,
              const ompl::base::State* distal, ompl::base::State* out) {
  space.copyState(out, proximal);
  const int d = space.sectionCount() - 1;
  space.setKappa(out, d, space.kappa(distal, d));
  space.setLength(out, d, space.length(distal, d));
}

}  // namespace cgrasp
