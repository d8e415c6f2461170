/// \file TablePlane.h
/// The table plane from a point cloud: RANSAC (Fischler and Bolles, "Random sample
/// consensus", CACM 1981) over three-point hypotheses (a fixed-seed
/// generator, so the same cloud always gives the same plane), restricted to planes within a
/// tilt of the base frame's +y (a calibrated camera knows roughly where "up" is, which keeps
/// walls and box sides from winning), scored on an evenly strided subset for speed, then
/// refined by least squares on all inliers (twice: the refit plane gathers a cleaner set).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace cgrasp::perception {

/// A plane height(p) = normal . p + offset, with a unit normal pointing up (normal.y > 0).
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  double offset = 0.0;
  /// Signed distance of p above the plane, m.
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  /// Angle between the normal and the base frame's +y, rad.
  double tilt() const;
};

/// The table plane found in a cloud, and how well it is supported.
struct PlaneFit {
  Plane plane;
  bool found = false;
  int inliers = 0;     ///< points within the threshold of the final plane
  int points = 0;      ///< points considered
  double rms = 0.0;    ///< RMS distance of the inliers from the plane, m
  int iterations = 0;  ///< RANSAC hypotheses drawn
};

struct RansacOptions {
  int max_iterations = 500;
  /// Inlier distance, m: about three times the depth noise at the table's distance.
  double threshold = 0.008;
  /// Largest accepted angle between the plane normal and +y, rad.
  double max_tilt = 0.35;
  /// Stop once this confidence of having drawn an all-inlier sample is reached.
  double confidence = 0.999;
  /// Hypotheses are scored on at most this many points (evenly strided).
  int max_scored_points = 20000;
  /// A plane needs at least this fraction of the points as inliers to count as found.
  double min_inlier_fraction = 0.2;
  std::uint64_t seed = 1;
};

/// RANSAC plane fit with least-squares refinement (see the file comment). `found` is false
/// when fewer than 3 points are given or no admissible plane has enough inliers.
PlaneFit fitPlaneRansac(const std::vector<Eigen::Vector3d>& points,
                        const RansacOptions& options = {});

/// Least-squares plane through the points (smallest principal axis of their covariance),
/// normal oriented up. Requires at least 3 non-collinear points.
Plane fitPlaneLeastSquares(const std::vector<Eigen::Vector3d>& points);

/// Scores a given plane on the cloud (inliers, RMS) without fitting; used for the
/// calibrated table y = 0, so both modes report the same figures.
PlaneFit evaluatePlane(const Plane& plane, const std::vector<Eigen::Vector3d>& points,
                       double threshold);

}  // namespace cgrasp::perception
