/// \file TimeParameterization.h
/// Turns a path of configurations into a timed trajectory the arm can execute.
///
/// Each segment between two waypoints is executed as the straight motion in
/// configuration space that the path means (CONVENTIONS.md §2): every variable follows
/// one shared rest-to-rest trapezoidal profile, scaled so that no variable exceeds its
/// rate or acceleration limit. Stopping at each waypoint keeps the executed shape on the
/// planned (certified) interpolation; blending corners would leave it. The paper's arm
/// runs open loop and slowly for the same reason (Sec. VI).
///
/// The profile's cruise is also slow enough for the arm to track: a pneumatic section
/// trails its setpoint by its time constant plus its dead time (ArmDynamics.h), so a
/// section tip commanded at speed v is about v (tau + dead time) behind. The commanded
/// section tips move at most half the follower's tracking limit per (tau + dead time),
/// the largest of the sections'. The rates alone allowed a sweep of section 1 that
/// moved a tip 0.29 m/s and left the simulated arm 5.5 cm behind, and the follower's
/// watchdog stopped the run.
#pragma once

#include <cstddef>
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

/// m: the follower's default tracking limit (FollowerOptions::tracking_limit).
constexpr double kDefaultTrackingLimit = 0.05;
/// The most setpoints parameterize() makes (2.8 h at the default 10 ms period); longer
/// trajectories are refused as input mistakes.
constexpr std::size_t kMaxSetpoints = 1000000;

class TimeParameterizer {
 public:
  /// Limits from the arm file's rate keys; accelerations default to reaching the rate
  /// limit in `ramp_time` seconds (arm files without rate keys get their defaults). The
  /// section tips' speed is bounded for the follower's `tracking_limit` (see the file
  /// comment; infinity: rates only).
  explicit TimeParameterizer(const Arm& arm, double ramp_time = 0.5,
                             double tracking_limit = kDefaultTrackingLimit);
  /// Explicit limits, one entry per section.
  TimeParameterizer(const Arm& arm, std::vector<SectionRateLimits> limits,
                    double tracking_limit = kDefaultTrackingLimit);

  /// Times `path` (at least one configuration) and samples it every `period` seconds.
  /// InputError when that would take more than kMaxSetpoints setpoints.
  Trajectory parameterize(const std::vector<Configuration>& path, double period) const;

  /// The shortest rest-to-rest duration of the straight motion a -> b under the limits.
  double segmentDuration(const Configuration& a, const Configuration& b) const;

  const std::vector<SectionRateLimits>& limits() const { return limits_; }
  /// m/s: the largest speed of a commanded section tip (infinite when the arm has no lag).
  double tipSpeedLimit() const { return tip_speed_; }

 private:
  /// Normalised progress u(t) in [0, 1] and du/dt along one segment of duration `total`.
  struct Profile {
    double velocity, acceleration, duration;
  };
  Profile profile(const Configuration& a, const Configuration& b) const;

  Arm arm_;
  std::vector<SectionRateLimits> limits_;
  double tip_speed_;
};

}  // namespace cgrasp
