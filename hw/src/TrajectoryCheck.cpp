#include "cgrasp/hw/TrajectoryCheck.h"

#include <cmath>
#include <sstream>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

namespace {
void requireInRange(double v, const Range& r, const std::string& where) {
  if (!std::isfinite(v) || !r.contains(v, 1e-9)) {
    std::ostringstream os;
    os << where << " = " << v << " is outside the arm's range [" << r.min << ", " << r.max << "]";
    throw InputError(os.str());
  }
}
}  // namespace

void checkTrajectory(const Arm& arm, const std::vector<Configuration>& path,
                     const Trajectory& trajectory, double rate_tolerance) {
  const int n = arm.sectionCount();
  for (size_t k = 0; k < path.size(); ++k) {
    const Configuration& q = path[k];
    const std::string where = "path waypoint " + std::to_string(k) + ": ";
    if (q.sections() != n)
      throw InputError(where + "has " + std::to_string(q.sections()) + " sections, the arm " +
                       std::to_string(n));
    for (int i = 0; i < n; ++i) {
      const SectionSpec& s = arm.section(i);
      const std::string idx = "[" + std::to_string(i) + "]";
      requireInRange(q.kappa[i], s.kappa, where + "kappa" + idx);
      requireInRange(q.length[i], s.length, where + "length" + idx);
      requireInRange(q.phi[i], s.phi.value_or(Range{0.0, 0.0}), where + "phi" + idx);
      if (!s.admits(q.kappa[i], q.length[i], 1e-9)) {
        throw InputError(where + "kappa" + idx + ", length" + idx +
                         " are outside the section's coupled limits");
      }
    }
  }
  const auto& points = trajectory.points;
  for (size_t k = 1; k < points.size(); ++k) {
    const double dt = points[k].time - points[k - 1].time;
    for (int i = 0; i < n; ++i) {
      const SectionSpec& s = arm.section(i);
      const double changes[3] = {points[k].q.kappa[i] - points[k - 1].q.kappa[i],
                                 points[k].q.length[i] - points[k - 1].q.length[i],
                                 wrapAngle(points[k].q.phi[i] - points[k - 1].q.phi[i])};
      const double rates[3] = {s.kappa_rate, s.length_rate, s.phi_rate};
      const char* names[3] = {"kappa", "length", "phi"};
      for (int v = 0; v < 3; ++v) {
        if (std::abs(changes[v]) > rates[v] * std::max(dt, 0.0) * (1.0 + rate_tolerance) + 1e-12) {
          std::ostringstream os;
          os << "setpoint " << k << " (t = " << points[k].time << " s): " << names[v] << "[" << i
             << "] changes at " << std::abs(changes[v]) / dt << " per s, above its rate "
             << rates[v];
          throw InputError(os.str());
        }
      }
    }
  }
}

}  // namespace cgrasp
