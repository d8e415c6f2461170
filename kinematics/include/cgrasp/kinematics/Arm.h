/// \file Arm.h
/// The arm model: N constant-curvature sections with their actuation limits.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// A closed interval [min, max].
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool contains(double v, double tolerance = 0.0) const {
    return v >= min - tolerance && v <= max + tolerance;
  }
  double width() const { return max - min; }
  double maxAbs() const;  ///< largest |v| over the range
};

/// Defaults of the optional arm-file keys (docs/HARDWARE.md): a slow pneumatic section.
constexpr double kDefaultKappaRate = 0.5;          ///< 1/(m s)
constexpr double kDefaultLengthRate = 0.02;        ///< m/s
constexpr double kDefaultPhiRate = 1.0;            ///< rad/s
constexpr double kDefaultTimeConstant = 0.2;       ///< s: settles to 1 % within a second
constexpr double kDefaultBendingStiffness = 20.0;  ///< N m^2 (physics only)
constexpr double kDefaultSectionMass = 0.5;        ///< kg (physics only)

/// Limits and geometry of one section.
struct SectionSpec {
  Range kappa;          ///< curvature range, 1/m
  Range length;         ///< length range, m
  double radius = 0.0;  ///< tube radius of the section's body, m
  /// Twist range (rad) of a spatial arm's section; absent for a planar section.
  std::optional<Range> phi;
  /// Actuation rate limits (1/(m s), m/s, rad/s): time parameterisation keeps within them
  /// and the arm's controller refuses setpoints that exceed them (CONVENTIONS.md §8). The
  /// defaults are the shipped OctArm's slow pneumatic rates (docs/HARDWARE.md).
  double kappa_rate = kDefaultKappaRate;
  double length_rate = kDefaultLengthRate;
  double phi_rate = kDefaultPhiRate;
  /// Actuator response: each variable follows its setpoint through a first-order lag of
  /// this time constant (s) after a pure dead time (s). Used by the simulated arms.
  double time_constant = kDefaultTimeConstant;
  double dead_time = 0.0;
  /// Physics (docs/PHYSICS.md): the section's bending stiffness EI (N m^2), which sets how
  /// hard its actuators hold the commanded curvature and so the grip a wrap produces,
  /// and its mass (kg), spread evenly along it.
  double bending_stiffness = kDefaultBendingStiffness;
  double mass = kDefaultSectionMass;
  /// Coupled limits: a convex polygon of admissible (kappa, length) pairs, counter-
  /// clockwise. Empty means the box kappa x length. The OctArm cannot reach extreme
  /// curvature and extreme length together (paper, Sec. VI), which a box cannot express.
  std::vector<Eigen::Vector2d> coupled_limits;

  /// True when (kappa, s) lies in the box and in the coupled polygon, if any.
  bool admits(double kappa_value, double s, double tolerance = 1e-12) const;
};

/// An arm of N constant-curvature sections, base first (Jones & Walker 2006).
class Arm {
 public:
  /// Validates the model; throws InputError naming the offending section and key.
  Arm(std::string name, std::vector<SectionSpec> sections);

  const std::string& name() const { return name_; }
  int sectionCount() const { return static_cast<int>(sections_.size()); }
  const SectionSpec& section(int i) const { return sections_[static_cast<size_t>(i)]; }
  const std::vector<SectionSpec>& sections() const { return sections_; }
  /// A spatial arm has a phi range on at least one section.
  bool isSpatial() const;
  /// Longest reach of the backbone: the sum of the sections' largest lengths.
  double maxTotalLength() const;

  /// True when every section's (kappa, length, phi) is within its limits.
  bool admits(const Configuration& q, double tolerance = 1e-12) const;
  /// Why `q` is not admitted: its first variable outside a range, as "kappa[2] = 9 is
  /// outside the section's range [-4.7, 4.7]" (a NaN is outside every range), else a
  /// section outside its coupled limits, or a section count that is not the arm's. Empty
  /// exactly when admits(q, tolerance).
  std::string violation(const Configuration& q, double tolerance = 1e-12) const;
  /// The configuration clamped into every box range (coupled polygons are not projected).
  Configuration clamp(const Configuration& q) const;
  /// The configuration with every variable at the middle of its range.
  Configuration midConfiguration() const;

 private:
  std::string name_;
  std::vector<SectionSpec> sections_;
};

}  // namespace cgrasp
