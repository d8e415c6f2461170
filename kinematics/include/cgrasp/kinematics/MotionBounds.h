/// \file MotionBounds.h
/// How far the backbone can move when the configuration changes: the derivative
/// bounds behind the state space's metric and the certified motion validator.
///
/// A backbone point is followed at a fixed fraction of its section's length. For
/// section i with downstream length L_i = sum_{k>i} s_k, every such point satisfies
///   |dp/dkappa_i| <= s_i^2 / 2 + s_i L_i,
///   |dp/ds_i|     <= 1 + |kappa_i| L_i,
///   |dp/dphi_i|   <= s_i + L_i,
/// since kappa_i turns the arc by at most s_i, each unit of s_i moves the tip by at
/// most 1 and turns the rest of the arm by kappa_i, and phi_i rotates the rest about
/// the base tangent of section i. Summing |change| x bound gives an upper bound on the
/// displacement of every backbone point along a linearly interpolated motion
/// (hence on the Hausdorff distance between the two backbones).
#pragma once

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Upper bounds (metres per unit of each variable) on backbone point speed.
struct SectionSensitivity {
  double kappa = 0.0;   ///< m per (1/m)
  double length = 0.0;  ///< m per m
  double phi = 0.0;     ///< m per rad
};

/// Sensitivities given the largest |kappa_i| and the largest s_i that can occur.
/// `out` must hold max_length.size() entries.
void sectionSensitivities(const SectionVector& max_abs_kappa, const SectionVector& max_length,
                          SectionSensitivity* out);

/// Sensitivities valid over the arm's whole range of configurations.
std::vector<SectionSensitivity> globalSensitivities(const Arm& arm);

/// An upper bound on how far any backbone point moves along the linear interpolation
/// from `a` to `b` (CONVENTIONS.md §2). Exact bounds use the larger endpoint values,
/// which dominate every intermediate one.
double displacementBound(const Configuration& a, const Configuration& b);

}  // namespace cgrasp
