/// \file ArcCapsules.h
/// Covering a section's tube with capsules on the chords of equal sub-arcs.
///
/// A sub-arc of length ds and curvature kappa stays within its sagitta
/// h = (1 - cos(kappa ds / 2)) / |kappa| = (ds/2) |cosc(kappa ds / 2)| of its chord, so the
/// capsule on the chord with radius rho + h contains the tube of radius rho around the
/// sub-arc, and exceeds it by at most 2h. For a largest excess e the sub-arc angle must not
/// exceed 2 acos(1 - e|kappa|/2) = 4 asin(sqrt(e|kappa|/4)), so
///   N = ceil(|kappa| s / (4 asin y)),  y = sqrt(e |kappa| / 4),
/// written as N = ceil((y s / e) (y / asin y)), which is finite and continuous through
/// kappa = 0 (a straight section gets one capsule whose sagitta is 0).
#pragma once

#include <Eigen/Core>

#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp {

/// Most capsules one section gets. Beyond it the sub-arcs grow and the sagitta with them,
/// so the cover stays conservative; only the excess exceeds the requested one.
constexpr int kMaxCapsulesPerSection = 64;

/// A chord a -> b and the sagitta of its sub-arc (add to a tube radius for the capsule).
struct ChordCapsule {
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double sagitta = 0.0;
};

/// Number of capsules for a section of curvature kappa and length s, largest excess e.
int capsuleCount(double kappa, double s, double excess);

/// Writes the chord capsules of the section leaving `base`; returns how many.
/// `out` must hold kMaxCapsulesPerSection entries. Allocation-free.
int coverSection(const PlanarPose& base, double kappa, double s, double excess, ChordCapsule* out);

}  // namespace cgrasp
