/// \file ConvexHull.h
/// Planar outlines of sensed point sets: the convex hull by Andrew's monotone chain
/// (O(n log n), exact orientation tests on the input doubles, collinear and duplicate points
/// dropped), and a vertex-removal simplification whose error against the original hull is
/// bounded, so a simplified outline stays within `tolerance` of what was seen.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp::perception {

/// Convex hull, counter-clockwise in (x, z) (positive signed area, as SceneObject::outline),
/// starting at the lowest-x (then lowest-z) point, without collinear or repeated vertices.
/// Fewer than 3 vertices when the points are all collinear or fewer than 3 distinct.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// Removes vertices of a convex counter-clockwise polygon while every removed original
/// vertex stays within `tolerance` of the new outline (so the Hausdorff distance to the
/// input is at most `tolerance`; the result lies inside the input). Keeps at least
/// `min_vertices` (>= 3). Cheapest removal first.
std::vector<Eigen::Vector2d> simplifyConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                                   double tolerance, int min_vertices = 3);

/// Signed area (positive counter-clockwise) of a polygon in (x, z): the one in
/// kinematics/PlanarPrimitives.h.
using cgrasp::signedArea;

/// Distance from p to the closed segment [a, b].
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b);

/// Symmetric Hausdorff distance between two closed polygon outlines (boundaries, not
/// areas), evaluated at the vertices and every 0.5 mm along the edges, so it is exact to
/// within 0.5 mm. Meant for checking outlines against ground truth, not for inner loops.
double hausdorffDistance(const std::vector<Eigen::Vector2d>& a,
                         const std::vector<Eigen::Vector2d>& b);

}  // namespace cgrasp::perception
