/// \file ObjectCircle.h
/// Object circles (paper, Sec. II-B): the circle a wrapping section's backbone lies on,
/// and the minimum enclosing circle of a sensed object polygon.
///
/// The minimum enclosing circle is Welzl's randomised incremental algorithm written as
/// the usual three nested loops (no recursion, so 10,000 vertices cannot overflow the
/// stack), expected linear time after a shuffle with a fixed-seed generator, so the same
/// polygon always gives the same circle. Points count as inside a circle within a
/// relative tolerance of 1e-12, which makes duplicates and collinear runs harmless.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace cgrasp {

/// A circle on the table plane (x, z), metres.
struct ObjectCircle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Checks an object polygon: at least 3 vertices, all finite, not all collinear (which
/// also rules out fewer than 3 distinct vertices). Throws InputError naming `what`.
void requireValidPolygon(const std::vector<Eigen::Vector2d>& polygon, const char* what = "polygon");

/// Minimum enclosing circle of the vertices (either winding, convex or not). Throws
/// InputError for an invalid polygon (see requireValidPolygon). Expected O(n).
ObjectCircle minimumEnclosingCircle(const std::vector<Eigen::Vector2d>& polygon);

/// True when p lies in the closed disc, within `tolerance` metres.
inline bool encloses(const ObjectCircle& c, const Eigen::Vector2d& p, double tolerance = 0.0) {
  return (p - c.center).norm() <= c.radius + tolerance;
}

}  // namespace cgrasp
