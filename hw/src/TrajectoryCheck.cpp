#include "cgrasp/hw/TrajectoryCheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

std::string rateViolation(const Arm& arm, const Configuration& from, const Configuration& to,
                          double seconds, double factor, double absolute) {
  const double allowance = factor * std::max(seconds, 0.0);
  for (int i = 0; i < arm.sectionCount(); ++i) {
    const SectionSpec& s = arm.section(i);
    const double changes[3] = {to.kappa[i] - from.kappa[i], to.length[i] - from.length[i],
                               wrapAngle(to.phi[i] - from.phi[i])};
    const double rates[3] = {s.kappa_rate, s.length_rate, s.phi_rate};
    const char* names[3] = {"kappa", "length", "phi"};
    for (int v = 0; v < 3; ++v) {
      if (std::abs(changes[v]) > rates[v] * allowance + absolute) {
        std::ostringstream os;
        os << names[v] << "[" << i << "] changes by " << changes[v] << " in " << seconds
           << " s, beyond its rate " << rates[v];
        return os.str();
      }
    }
  }
  return "";
}

void checkTrajectory(const Arm& arm, const std::vector<Configuration>& path,
                     const Trajectory& trajectory, double rate_tolerance) {
  for (size_t k = 0; k < path.size(); ++k) {
    const std::string why = arm.violation(path[k], 1e-9);
    if (!why.empty()) throw InputError("path waypoint " + std::to_string(k) + ": " + why);
  }
  const auto& points = trajectory.points;
  for (size_t k = 1; k < points.size(); ++k) {
    const std::string why =
        rateViolation(arm, points[k - 1].q, points[k].q, points[k].time - points[k - 1].time,
                      1.0 + rate_tolerance, 1e-12);
    if (!why.empty()) {
      std::ostringstream os;
      os << "setpoint " << k << " (t = " << points[k].time << " s): " << why;
      throw InputError(os.str());
    }
  }
}

}  // namespace cgrasp
