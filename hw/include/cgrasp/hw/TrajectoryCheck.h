/// \file TrajectoryCheck.h
/// The last check before anything is sent to an arm: every waypoint inside the arm's
/// ranges and every setpoint-to-setpoint change within its rates.
#pragma once

#include <string>
#include <vector>

#include "cgrasp/hw/TimeParameterization.h"

namespace cgrasp {

/// The first variable whose change from `from` to `to` exceeds its rate limit over
/// `seconds` (times `factor`, plus `absolute`), as "kappa[2] changes by 0.3 in 0.01 s,
/// beyond its rate 1"; empty when every change is within. The one rate rule of the host's
/// pre-send check and the controller's SetpointGate.
std::string rateViolation(const Arm& arm, const Configuration& from, const Configuration& to,
                          double seconds, double factor, double absolute);

/// Throws InputError naming the first waypoint (or setpoint) and variable that leaves
/// the arm's ranges or, between consecutive setpoints, exceeds a rate by more than
/// `rate_tolerance` (relative).
void checkTrajectory(const Arm& arm, const std::vector<Configuration>& path,
                     const Trajectory& trajectory, double rate_tolerance = 1e-6);

}  // namespace cgrasp
