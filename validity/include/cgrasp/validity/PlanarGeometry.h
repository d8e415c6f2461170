/// \file PlanarGeometry.h
/// Exact distances between circular arcs, points and segments in the table plane (x, z).
///
/// An arc is written in its start frame as p(u) = P + u sinc(kappa u) T + u cosc(kappa u) N
/// (T the start tangent, N the start normal of CONVENTIONS.md §1), which is exact and
/// continuous through kappa = 0, so a segment is simply an arc of zero curvature. The closest
/// point of an arc to a point q follows from the tangency condition (q - p(u)) . t(u) = 0,
/// whose solution is theta = kappa u = atan2(kappa a, 1 - kappa b) in the start frame
/// coordinates (a, b) of q; it is evaluated through atan(z)/z so it stays exact as kappa -> 0.
/// The distance between two arcs is the minimum over a finite candidate set that contains
/// every local minimiser: endpoint-to-arc distances, the points whose normals are parallel
/// to the line of centres (the common normals), and the intersections of the two circles
/// (found from their radical line, written so that it too is continuous in both curvatures).
/// Every candidate is a true distance between points of the two arcs (or an upper bound
/// of one), so the minimum is exact to rounding.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "cgrasp/kinematics/PlanarPrimitives.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp {

/// Axis-aligned box in the table plane: min/max of x (index 0) and z (index 1).
struct Box2 {
  Eigen::Vector2d lo{std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  Eigen::Vector2d hi{-std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};

  void extend(const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Box2 inflated(double r) const {
    Box2 b;
    b.lo = lo.array() - r;
    b.hi = hi.array() + r;
    return b;
  }
  bool overlaps(const Box2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  /// Euclidean distance between the two boxes (0 when they overlap): a lower bound on the
  /// distance between anything inside them.
  double distance(const Box2& o) const {
    const double dx = std::max({0.0, o.lo.x() - hi.x(), lo.x() - o.hi.x()});
    const double dz = std::max({0.0, o.lo.y() - hi.y(), lo.y() - o.hi.y()});
    return std::sqrt(dx * dx + dz * dz);
  }
};

/// A circular arc (or a segment when kappa = 0) of length s leaving P with unit tangent T
/// and unit normal N = the normal of CONVENTIONS.md §1 (centre of curvature at P + N/kappa).
struct Arc {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d tangent{0.0, 1.0};
  Eigen::Vector2d normal{-1.0, 0.0};
  double kappa = 0.0;
  double length = 0.0;

  /// The arc leaving `start` with heading psi (CONVENTIONS.md §1).
  static Arc fromHeading(const Eigen::Vector2d& start, double psi, double kappa, double length);
  /// The straight segment from a to b.
  static Arc segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

  /// The point at arc length u (not clamped).
  Eigen::Vector2d pointAt(double u) const;
  Eigen::Vector2d end() const { return pointAt(length); }
  /// Unit tangent at arc length u.
  Eigen::Vector2d tangentAt(double u) const;
  /// A box containing the whole arc (exact for turns up to pi, else the circle's box).
  Box2 bounds() const;
};

/// Arc length of the point of `arc` closest to q.
double closestParameter(const Arc& arc, const Eigen::Vector2d& q);
/// Distance from q to the arc.
double distance(const Arc& arc, const Eigen::Vector2d& q);
/// Distance between two arcs (either may be a segment).
double distance(const Arc& a, const Arc& b);

}  // namespace cgrasp
