/// \file GraspExecutor.h
/// The execution stage of the paper's grasp sequence (Sec. VI): drive the arm along a
/// certified timed trajectory, wait, and, where the back end can, lift and check the
/// object is held. One interface for every back end, so that the whole operation
/// (`cgrasp run`, runGrasp) does not care which arm it drives: an ArmInterface (the real
/// arm over §8, the in-process simulated arm) through ArmGraspExecutor here, or the
/// physics arm (physics/PhysicsGraspExecutor.h), which also lifts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

/// What the execution stage did.
struct ExecutionReport {
  FollowReport follow;  ///< the run along the trajectory
  double waited = 0.0;  ///< s held at the grasp after reaching it
  /// Set by back ends that lift: whether the object rose and stayed (CONVENTIONS.md §10).
  std::optional<bool> lifted;
  double lift_time = 0.0;  ///< s spent lifting and holding (0 without a lift)
  std::string summary;     ///< one line for people: what the back end saw
};

class GraspExecutor {
 public:
  virtual ~GraspExecutor() = default;
  /// Drives `trajectory` (timed from `path`, planned in `scene`), then waits `delay` s.
  virtual ExecutionReport execute(const Scene& scene, const std::vector<Configuration>& path,
                                  const Trajectory& trajectory, double delay) = 0;

  /// Replanning from new frames needs a back end that can be halted mid-way and sent on
  /// from where it holds: then drive() and hold() stand for execute()'s two halves.
  virtual bool canReplan() const { return false; }
  /// Drives `trajectory`, asking `monitor` before every setpoint (TrajectoryFollower.h);
  /// after a halt the arm holds where it is (§8's STOP). Throws std::logic_error unless
  /// canReplan().
  virtual FollowReport drive(const Trajectory& trajectory, const FollowMonitor& monitor);
  /// Holds the arm where it is for `delay` s; returns the time waited. Throws
  /// std::logic_error unless canReplan().
  virtual double hold(double delay);
  /// The arm's newest measured state (read now), where the back end has one.
  virtual std::optional<Configuration> measuredState() { return std::nullopt; }
};

/// An ArmInterface behind the follower: reaches, then holds for the delay on the same clock.
class ArmGraspExecutor : public GraspExecutor {
 public:
  /// `arm` and `clock` must outlive the executor.
  ArmGraspExecutor(ArmInterface& arm, FollowerClock& clock, FollowerOptions options = {})
      : arm_(arm), clock_(clock), options_(options) {}
  ExecutionReport execute(const Scene& scene, const std::vector<Configuration>& path,
                          const Trajectory& trajectory, double delay) override;
  bool canReplan() const override { return true; }
  FollowReport drive(const Trajectory& trajectory, const FollowMonitor& monitor) override;
  double hold(double delay) override;
  std::optional<Configuration> measuredState() override;

 private:
  ArmInterface& arm_;
  FollowerClock& clock_;
  FollowerOptions options_;
};

}  // namespace cgrasp
