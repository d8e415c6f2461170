#include "cgrasp/physics/PhysicsGraspExecutor.h"

#include <sstream>

namespace cgrasp {

ExecutionReport PhysicsGraspExecutor::execute(const Scene& scene,
                                              const std::vector<Configuration>& path,
                                              const Trajectory& trajectory, double delay) {
  SimulationOptions options = options_;
  options.delay = delay;
  last_ = simulateGrasp(scene, path, trajectory, options);
  ExecutionReport report;
  report.follow = last_.execution;
  if (!report.follow.reached()) {
    report.summary =
        std::string("aborted (") + toString(report.follow.outcome) + "): " + report.follow.message;
    return report;
  }
  report.waited = delay;
  report.lifted = last_.lifted;
  report.lift_time = options.lift_duration + options.hold;
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << (last_.lifted ? "lifted" : "not lifted") << ": rise " << last_.rise * 1e3 << " mm, slip "
     << last_.slip * 1e3 << " mm, grip up to " << last_.max_grip_force << " N";
  report.summary = os.str();
  return report;
}

}  // namespace cgrasp
