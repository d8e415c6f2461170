/// \file ArmDynamics.h
/// A simulated pneumatic arm's actuators: every variable (kappa, length, phi of each
/// section) follows its target through a pure dead time, then a first-order lag, with its
/// rate limited to the arm file's rates. The section's `time_constant` and `dead_time`
/// keys set the response (defaults: 0.2 s and none, so a held setpoint is reached to 1 %
/// within about a second).
#pragma once

#include <deque>
#include <utility>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

class ArmDynamics {
 public:
  /// The arm at rest at `initial`, targeting it, at time `time` (s).
  ArmDynamics(const Arm& arm, const Configuration& initial, double time = 0.0);

  /// A new target from `time` on (it takes effect after each section's dead time).
  void setTarget(const Configuration& target, double time);
  /// Integrates the actuators up to `time`; earlier times are ignored.
  void advance(double time);
  /// Holds the arm where it is now: the target becomes the measured configuration.
  void hold();
  /// Fault injection: a stuck arm keeps its configuration whatever the target.
  void setStuck(bool stuck) { stuck_ = stuck; }

  const Configuration& measured() const { return measured_; }
  double time() const { return time_; }

 private:
  /// The target in force for section `i` at time t (after its dead time).
  const Configuration& targetAt(int i, double t) const;
  void step(double dt);

  Arm arm_;
  Configuration measured_;
  double time_;
  std::deque<std::pair<double, Configuration>> targets_;  ///< (time set, target), oldest first
  double longest_dead_time_ = 0.0;
  bool stuck_ = false;
};

}  // namespace cgrasp
