/// \file Configuration.h
/// A continuum arm's configuration: curvature, length (and twist) of each section.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <initializer_list>

namespace cgrasp {

/// Most sections an arm may have; the bound keeps configurations on the stack.
constexpr int kMaxSections = 8;

/// One value per section, base first. Fixed capacity: never allocates.
using SectionVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxSections, 1>;

/// Controllable variables of an N-section arm (paper, Sec. II-A): kappa_i in 1/m,
/// length s_i in m, phi_i in rad (rotation of section i's plane from section i-1's;
/// all zero for a planar arm lying in the table's x-z plane).
struct Configuration {
  SectionVector kappa;
  SectionVector length;
  SectionVector phi;

  Configuration() = default;
  /// A zero configuration of `sections` sections.
  explicit Configuration(int sections)
      : kappa(SectionVector::Zero(sections)),
        length(SectionVector::Zero(sections)),
        phi(SectionVector::Zero(sections)) {}
  /// A planar configuration (phi = 0).
  Configuration(const SectionVector& k, const SectionVector& s)
      : kappa(k), length(s), phi(SectionVector::Zero(k.size())) {}
  Configuration(std::initializer_list<double> k, std::initializer_list<double> s)
      : Configuration(static_cast<int>(k.size())) {
    int i = 0;
    for (double v : k) kappa[i++] = v;
    i = 0;
    for (double v : s) length[i++] = v;
  }

  int sections() const { return static_cast<int>(kappa.size()); }
  double totalLength() const { return length.sum(); }
};

/// True when a and b have the same sections and equal values, coordinate by coordinate.
inline bool sameConfiguration(const Configuration& a, const Configuration& b) {
  return a.sections() == b.sections() && a.kappa == b.kappa && a.length == b.length &&
         a.phi == b.phi;
}

/// The angle x wrapped into [-pi, pi], as std::remainder(x, 2 pi) gives it; angles already
/// there (every planar phi) skip the slow remainder.
inline double wrapAngle(double x) {
  constexpr double kPi = 3.14159265358979323846;
  return std::abs(x) <= kPi ? x : std::remainder(x, 2.0 * kPi);
}

/// Componentwise linear interpolation of kappa and length, shortest-angle for phi
/// (CONVENTIONS.md §2): the arm's motion between two waypoints of a path.
Configuration interpolate(const Configuration& from, const Configuration& to, double t);

}  // namespace cgrasp
