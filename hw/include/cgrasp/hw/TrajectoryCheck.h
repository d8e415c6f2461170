/// \file TrajectoryCheck.h
/// The last check before anything is sent to an arm: every waypoint inside the arm's
/// ranges and every setpoint-to-setpoint change within its rates.
#pragma once

#include <vector>

#include "cgrasp/hw/TimeParameterization.h"

namespace cgrasp {

/// Throws InputError naming the first waypoint (or setpoint) and variable that leaves
/// the arm's ranges or, between consecutive setpoints, exceeds a rate by more than
/// `rate_tolerance` (relative).
void checkTrajectory(const Arm& arm, const std::vector<Configuration>& path,
                     const Trajectory& trajectory, double rate_tolerance = 1e-6);

}  // namespace cgrasp
