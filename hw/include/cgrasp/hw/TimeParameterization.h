/// \file TimeParameterization.h
/// Turns a path of configurations into a timed trajectory the arm can execute.
///
/// Each segment between two waypoints is executed as the straight motion in
/// configuration space that the path means (CONVENTIONS.md §2): every variable follows
/// one shared rest-to-rest trapezoidal profile, scaled so that no variable exceeds its
/// rate or acceleration limit. Stopping at each waypoint keeps the executed shape on the
/// planned (certified) interpolation; blending corners would leave it. The paper's arm
/// runs open loop and slowly for the same reason (Sec. VI).
#pragma once

#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Per-variable limits of one section: rates (1/(m s), m/s, rad/s) and accelerations.
struct SectionRateLimits {
  double kappa_rate, length_rate, phi_rate;
  double kappa_acceleration, length_acceleration, phi_acceleration;
};

/// One setpoint of a trajectory.
struct TrajectoryPoint {
  double time = 0.0;   ///< s from the start
  Configuration q;     ///< setpoint
  Configuration rate;  ///< d q / d t (kappa, length, phi rates)
};

/// A timed trajectory: the waypoints' times and a sampled setpoint stream.
struct Trajectory {
  std::vector<double> waypoint_times;   ///< time at which each path waypoint is reached
  std::vector<TrajectoryPoint> points;  ///< setpoints at the control period, last one at rest
  double period = 0.01;                 ///< s between setpoints (the last may come sooner)
  double duration() const { return waypoint_times.empty() ? 0.0 : waypoint_times.back(); }
};

class TimeParameterizer {
 public:
  /// Limits from the arm file's rate keys; accelerations default to reaching the rate
  /// limit in `ramp_time` seconds (arm files without rate keys get their defaults).
  explicit TimeParameterizer(const Arm& arm, double ramp_time = 0.5);
  /// Explicit limits, one entry per section.
  TimeParameterizer(const Arm& arm, std::vector<SectionRateLimits> limits);

  /// Times `path` (at least one configuration) and samples it every `period` seconds.
  Trajectory parameterize(const std::vector<Configuration>& path, double period) const;

  /// The shortest rest-to-rest duration of the straight motion a -> b under the limits.
  double segmentDuration(const Configuration& a, const Configuration& b) const;

  const std::vector<SectionRateLimits>& limits() const { return limits_; }

 private:
  /// Normalised progress u(t) in [0, 1] and du/dt along one segment of duration `total`.
  struct Profile {
    double velocity, acceleration, duration;
  };
  Profile profile(const Configuration& a, const Configuration& b) const;

  Arm arm_;
  std::vector<SectionRateLimits> limits_;
};

}  // namespace cgrasp
