/// \file PlanarPrimitives.h
/// The few 2-D primitives of the table plane (x, z) that every module uses: cross
/// products, the perpendicular, the distance to a segment, and the signed area and area
/// centroid of a polygon. One home, so that an orientation convention is written once.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace cgrasp {

/// z-component of the 3-D cross product: a.x b.y - a.y b.x (> 0 when b is to the left of a).
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// cross(a - o, b - o): > 0 when o, a, b turn counter-clockwise.
inline double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return cross(a - o, b - o);
}

/// v turned a quarter counter-clockwise: (-v.y, v.x).
inline Eigen::Vector2d perp(const Eigen::Vector2d& v) {
  return {-v.y(), v.x()};
}

/// Squared distance from p to the closed segment [a, b] (the point a when b == a).
inline double squaredSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                     const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

/// Signed area of a polygon (shoelace): positive when its vertices run counter-clockwise.
inline double signedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i)
    area += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * area;
}

/// Centroid of a polygon's area (not of its vertices), either orientation; undefined for
/// a polygon of zero area.
inline Eigen::Vector2d areaCentroid(const std::vector<Eigen::Vector2d>& polygon) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double twice_area = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double w = cross(a, b);
    twice_area += w;
    sum += w * (a + b);
  }
  return sum / (3.0 * twice_area);
}

}  // namespace cgrasp
