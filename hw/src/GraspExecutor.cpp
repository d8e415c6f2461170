#include "cgrasp/hw/GraspExecutor.h"

namespace cgrasp {

ExecutionReport ArmGraspExecutor::execute(const Scene&, const std::vector<Configuration>&,
                                          const Trajectory& trajectory, double delay) {
  ExecutionReport report;
  TrajectoryFollower follower(arm_, clock_, options_);
  report.follow = follower.follow(trajectory);
  if (!report.follow.reached()) {
    report.summary =
        std::string("aborted (") + toString(report.follow.outcome) + "): " + report.follow.message;
    return report;
  }
  // The follower has sent STOP: the arm holds the grasp while the clock runs the wait.
  const double start = clock_.now();
  clock_.sleepUntil(start + delay);
  report.waited = clock_.now() - start;
  report.summary = "reached the grasp and held it";
  return report;
}

}  // namespace cgrasp
