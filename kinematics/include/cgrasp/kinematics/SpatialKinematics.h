/// \file SpatialKinematics.h
/// Forward kinematics of a spatial multi-section arm (Jones & Walker, IEEE T-RO 2006).
/// World frame: x, y up out of the table, z along the arm's base tangent. Section i
/// first rotates by phi_i about its base tangent, then bends in its local x-z plane
/// with the planar convention of CONVENTIONS.md §1; at phi = 0 it equals
/// PlanarKinematics.h exactly.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Transform from a section's base frame to its tip frame (z = tangent).
Eigen::Isometry3d sectionTransform(double kappa, double s, double phi);

/// Base frame (identity) followed by each section's tip frame, in the world frame.
std::vector<Eigen::Isometry3d> spatialTips(const Configuration& q);

/// The world-frame point at arc length u along section `section` (0-based).
Eigen::Vector3d spatialPointOnSection(const Configuration& q, int section, double u);

}  // namespace cgrasp
