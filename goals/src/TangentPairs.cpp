#include "cgrasp/goals/TangentPairs.h"

#include <cmath>

#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

std::vector<TangentPair> tangentPairs(const std::vector<Eigen::Vector2d>& polygon,
                                      const ObjectCircle& cir1, TangentPairRule rule) {
  std::vector<TangentPair> pairs;
  const double r1 = cir1.radius;
  const double on_tol = kOnCircleTolerance * r1;
  const int n = static_cast<int>(polygon.size());
  std::vector<int> tangent_vertices;
  for (int i = 0; i < n; ++i) {
    if ((polygon[static_cast<size_t>(i)] - cir1.center).norm() < r1 - on_tol) continue;
    bool duplicate = false;
    for (int j : tangent_vertices) {
      duplicate |=
          (polygon[static_cast<size_t>(j)] - polygon[static_cast<size_t>(i)]).norm() <= on_tol;
    }
    if (!duplicate) tangent_vertices.push_back(i);
  }
  for (int i1 : tangent_vertices) {
    const Eigen::Vector2d v1 = polygon[static_cast<size_t>(i1)];
    const Eigen::Vector2d u = (cir1.center - v1) / r1;
    // Per side of line v1-c1: the largest t and its vertex; a cir1 vertex blocks the side.
    double best_t[2] = {-1.0, -1.0};
    int best_v[2] = {-1, -1};
    bool blocked[2] = {false, false};
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& v = polygon[static_cast<size_t>(i)];
      const Eigen::Vector2d d = v - v1;
      const double offset = cross(u, d);
      const bool on_line = std::abs(offset) <= on_tol;
      const int side = offset > 0.0 ? 0 : 1;
      const bool on_cir1 = (v - cir1.center).norm() >= r1 - on_tol;
      if (on_cir1) {
        if (!on_line) blocked[side] = true;
        continue;
      }
      // |v - c1| < r1 implies d.u > |d|^2 / (2 r1) > 0, so t is finite and below r1.
      const double t = d.squaredNorm() / (2.0 * d.dot(u));
      if (rule == TangentPairRule::kAll) {
        bool duplicate = false;
        for (const auto& p : pairs) {
          duplicate |= p.v1_index == i1 && std::abs(p.cir2.radius - t) <= on_tol &&
                       (p.v2 - v).norm() <= on_tol;
        }
        if (!duplicate) pairs.push_back({cir1, {v1 + t * u, t}, v1, v, i1, i});
        continue;
      }
      if (on_line) continue;
      if (t > best_t[side]) {
        best_t[side] = t;
        best_v[side] = i;
      }
    }
    if (rule == TangentPairRule::kAll) continue;
    for (int side = 0; side < 2; ++side) {
      if (blocked[side] || best_v[side] < 0) continue;
      const double t = best_t[side];
      pairs.push_back({cir1,
                       {v1 + t * u, t},
                       v1,
                       polygon[static_cast<size_t>(best_v[side])],
                       i1,
                       best_v[side]});
    }
  }
  return pairs;
}

std::vector<TangentPair> tangentPairs(const std::vector<Eigen::Vector2d>& polygon,
                                      TangentPairRule rule) {
  return tangentPairs(polygon, minimumEnclosingCircle(polygon), rule);
}

}  // namespace cgrasp
