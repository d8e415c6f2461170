/// \file PlanarKinematics.h
/// Forward kinematics of a planar constant-curvature arm on the table's x-z plane
/// (CONVENTIONS.md §1). Every formula is exact at kappa = 0 through sinc forms.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp {

/// A point of the backbone in (x, z) and the heading psi of its tangent, measured
/// from +z towards -x.
struct PlanarPose {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

/// Backbone tangent for heading psi: (-sin psi, cos psi).
inline Eigen::Vector2d tangentAt(double psi) {
  return {-std::sin(psi), std::cos(psi)};
}
/// Backbone normal for heading psi: (-cos psi, -sin psi); the centre of curvature is
/// p + n / kappa.
inline Eigen::Vector2d normalAt(double psi) {
  return {-std::cos(psi), -std::sin(psi)};
}

/// The pose a distance s further along an arc of curvature kappa:
/// p' = p + s sinc(kappa s / 2) t(psi + kappa s / 2), psi' = psi + kappa s.
inline PlanarPose advance(const PlanarPose& from, double kappa, double s) {
  const double half_turn = 0.5 * kappa * s;
  PlanarPose to;
  to.point = from.point + s * sinc(half_turn) * tangentAt(from.heading + half_turn);
  to.heading = from.heading + kappa * s;
  return to;
}

/// The circle C_i a section lies on. For a straight section (kappa = 0) the centre is
/// at infinity: `curvature` is then 0 and `center` is not finite.
struct SectionCircle {
  Eigen::Vector2d center;
  double curvature = 0.0;  ///< signed; radius = 1 / |curvature|
  double radius() const { return 1.0 / std::abs(curvature); }
};

/// The circle of the arc that leaves `base` with curvature kappa.
inline SectionCircle sectionCircle(const PlanarPose& base, double kappa) {
  return {base.point + normalAt(base.heading) / kappa, kappa};
}

/// Base pose followed by each section's tip pose: `tips` must hold sections()+1 poses.
/// Allocation-free; the hot path of collision checking.
void planarTips(const Configuration& q, PlanarPose* tips);

/// Base pose followed by each section's tip pose.
std::vector<PlanarPose> planarTips(const Configuration& q);

/// The base, then `samples_per_section` poses evenly spaced along each section (the
/// last of each is that section's tip).
std::vector<PlanarPose> planarBackbone(const Configuration& q, int samples_per_section);

/// Backbone poses no more than `spacing` metres apart along the arc, base and every
/// section tip included.
std::vector<PlanarPose> planarBackboneAtSpacing(const Configuration& q, double spacing);

/// The pose at arc length u (clamped to [0, s_i]) along section `section` (0-based).
PlanarPose planarPointOnSection(const Configuration& q, int section, double u);

}  // namespace cgrasp
