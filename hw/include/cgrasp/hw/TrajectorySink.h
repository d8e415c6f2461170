/// \file TrajectorySink.h
/// Timed trajectories as files, for inspection, plotting or replay: CSV (a spreadsheet,
/// numpy or MATLAB reads it directly) and JSON.
#pragma once

#include <string>

#include "cgrasp/hw/TimeParameterization.h"

namespace cgrasp {

/// Writes the trajectory as CSV: time, then kappa_i, length_i, phi_i for every section,
/// then their rates. Throws InputError when the file cannot be written.
void writeTrajectoryCsv(const Trajectory& trajectory, const std::string& path);

/// Writes the trajectory as JSON: {"period", "duration", "waypoint_times",
/// "points": [{"time", "kappa", "length", "phi", "kappa_rate", "length_rate",
/// "phi_rate"}]}. Throws InputError when the file cannot be written.
void writeTrajectoryJson(const Trajectory& trajectory, const std::string& path);

}  // namespace cgrasp
