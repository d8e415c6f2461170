#include "cgrasp/hw/GraspExecutor.h"

#include <stdexcept>

namespace cgrasp {

FollowReport GraspExecutor::drive(const Trajectory&, const FollowMonitor&) {
  throw std::logic_error("this arm back end cannot be halted and replanned");
}

double GraspExecutor::hold(double) {
  throw std::logic_error("this arm back end cannot be halted and replanned");
}

ExecutionReport ArmGraspExecutor::execute(const Scene&, const std::vector<Configuration>&,
                                          const Trajectory& trajectory, double delay) {
  ExecutionReport report;
  report.follow = drive(trajectory, {});
  if (!report.follow.reached()) {
    report.summary =
        std::string("aborted (") + toString(report.follow.outcome) + "): " + report.follow.message;
    return report;
  }
  report.waited = hold(delay);
  report.summary = "reached the grasp and held it";
  return report;
}

FollowReport ArmGraspExecutor::drive(const Trajectory& trajectory, const FollowMonitor& monitor) {
  FollowerOptions options = options_;
  options.monitor = monitor;
  TrajectoryFollower follower(arm_, clock_, options);
  return follower.follow(trajectory);
}

std::optional<Configuration> ArmGraspExecutor::measuredState() {
  const HardwareStatus s = arm_.read(clock_.now(), 0.01);
  if (!s.isOk() || !arm_.latestState()) return std::nullopt;
  return arm_.latestState()->q;
}

double ArmGraspExecutor::hold(double delay) {
  // The follower has sent STOP: the arm holds where it is while the clock runs.
  const double start = clock_.now();
  clock_.sleepUntil(start + delay);
  return clock_.now() - start;
}

}  // namespace cgrasp
