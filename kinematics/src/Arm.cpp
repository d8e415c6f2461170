#include "cgrasp/kinematics/Arm.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

double Range::maxAbs() const {
  return std::max(std::abs(min), std::abs(max));
}

bool SectionSpec::admits(double kappa_value, double s, double tolerance) const {
  if (!kappa.contains(kappa_value, tolerance) || !length.contains(s, tolerance)) return false;
  const size_t n = coupled_limits.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = coupled_limits[i];
    const Eigen::Vector2d& b = coupled_limits[(i + 1) % n];
    const Eigen::Vector2d edge = b - a;
    if (cross(edge, Eigen::Vector2d(kappa_value, s) - a) < -tolerance * edge.norm()) return false;
  }
  return true;
}

namespace {

void requireFiniteRange(const Range& r, const std::string& where) {
  if (!std::isfinite(r.min) || !std::isfinite(r.max)) {
    throw InputError(where + ": limits must be finite numbers");
  }
  if (r.min > r.max) {
    std::ostringstream os;
    os << where << ": min " << r.min << " is greater than max " << r.max;
    throw InputError(os.str());
  }
}

void validateCoupledLimits(std::vector<Eigen::Vector2d>& polygon, const std::string& where) {
  if (polygon.empty()) return;
  if (polygon.size() < 3) throw InputError(where + ": needs at least 3 (kappa, length) vertices");
  for (const auto& v : polygon) {
    if (!v.allFinite()) throw InputError(where + ": vertices must be finite numbers");
  }
  const double area = signedArea(polygon);
  if (!(std::abs(area) > 0.0)) throw InputError(where + ": polygon has zero area");
  if (area < 0.0) std::reverse(polygon.begin(), polygon.end());
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = polygon[(i + 1) % n] - polygon[i];
    const Eigen::Vector2d e2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    if (cross(e1, e2) < 0.0) throw InputError(where + ": polygon is not convex");
  }
}

}  // namespace

Arm::Arm(std::string name, std::vector<SectionSpec> sections)
    : name_(std::move(name)), sections_(std::move(sections)) {
  if (sections_.empty()) throw InputError("arm '" + name_ + "': sections: no sections");
  if (sections_.size() > static_cast<size_t>(kMaxSections)) {
    throw InputError("arm '" + name_ + "': sections: at most " + std::to_string(kMaxSections) +
                     " sections are supported");
  }
  for (size_t i = 0; i < sections_.size(); ++i) {
    SectionSpec& sec = sections_[i];
    const std::string where = "sections[" + std::to_string(i) + "]";
    requireFiniteRange(sec.kappa, where + ".kappa");
    requireFiniteRange(sec.length, where + ".length");
    if (sec.length.min <= 0.0) throw InputError(where + ".length: min must be positive");
    if (!std::isfinite(sec.radius) || sec.radius < 0.0) {
      throw InputError(where + ".radius: must be a finite non-negative number");
    }
    if (sec.phi) requireFiniteRange(*sec.phi, where + ".phi");
    for (double rate : {sec.kappa_rate, sec.length_rate, sec.phi_rate}) {
      if (!std::isfinite(rate) || rate <= 0.0)
        throw InputError(where + ": rate limits must be positive finite numbers");
    }
    if (!std::isfinite(sec.time_constant) || sec.time_constant < 0.0)
      throw InputError(where + ".time_constant: must be a finite non-negative number");
    if (!std::isfinite(sec.dead_time) || sec.dead_time < 0.0)
      throw InputError(where + ".dead_time: must be a finite non-negative number");
    validateCoupledLimits(sec.coupled_limits, where + ".coupled_limits");
  }
}

bool Arm::isSpatial() const {
  return std::any_of(sections_.begin(), sections_.end(),
                     [](const SectionSpec& s) { return s.phi.has_value(); });
}

double Arm::maxTotalLength() const {
  double total = 0.0;
  for (const auto& s : sections_) total += s.length.max;
  return total;
}

bool Arm::admits(const Configuration& q, double tolerance) const {
  if (q.sections() != sectionCount()) return false;
  for (int i = 0; i < sectionCount(); ++i) {
    const SectionSpec& sec = section(i);
    if (!sec.admits(q.kappa[i], q.length[i], tolerance)) return false;
    const Range phi = sec.phi.value_or(Range{0.0, 0.0});
    if (!phi.contains(q.phi[i], tolerance)) return false;
  }
  return true;
}

std::string Arm::violation(const Configuration& q, double tolerance) const {
  if (q.sections() != sectionCount()) {
    return "has " + std::to_string(q.sections()) + " sections, the arm " +
           std::to_string(sectionCount());
  }
  for (int i = 0; i < sectionCount(); ++i) {
    const SectionSpec& sec = section(i);
    const std::string index = "[" + std::to_string(i) + "]";
    const Range phi = sec.phi.value_or(Range{0.0, 0.0});
    const std::tuple<const char*, double, Range> variables[3] = {
        {"kappa", q.kappa[i], sec.kappa},
        {"length", q.length[i], sec.length},
        {"phi", q.phi[i], phi}};
    for (const auto& [name, value, range] : variables) {
      if (!range.contains(value, tolerance)) {
        std::ostringstream os;
        os << name << index << " = " << value << " is outside the section's range [" << range.min
           << ", " << range.max << "]";
        return os.str();
      }
    }
    if (!sec.admits(q.kappa[i], q.length[i], tolerance)) {
      std::ostringstream os;
      os << "kappa" << index << ", length" << index << " = (" << q.kappa[i] << ", " << q.length[i]
         << ") are outside the section's coupled limits";
      return os.str();
    }
  }
  return "";
}

Configuration Arm::clamp(const Configuration& q) const {
  Configuration c = q;
  for (int i = 0; i < sectionCount(); ++i) {
    const SectionSpec& sec = section(i);
    c.kappa[i] = std::clamp(q.kappa[i], sec.kappa.min, sec.kappa.max);
    c.length[i] = std::clamp(q.length[i], sec.length.min, sec.length.max);
    const Range phi = sec.phi.value_or(Range{0.0, 0.0});
    c.phi[i] = std::clamp(q.phi[i], phi.min, phi.max);
  }
  return c;
}

Configuration Arm::midConfiguration() const {
  Configuration c(sectionCount());
  for (int i = 0; i < sectionCount(); ++i) {
    const SectionSpec& sec = section(i);
    c.kappa[i] = 0.5 * (sec.kappa.min + sec.kappa.max);
    c.length[i] = 0.5 * (sec.length.min + sec.length.max);
    const Range phi = sec.phi.value_or(Range{0.0, 0.0});
    c.phi[i] = 0.5 * (phi.min + phi.max);
  }
  return c;
}

}  // namespace cgrasp
