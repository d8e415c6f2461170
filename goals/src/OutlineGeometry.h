// Point-in-outline test shared by the contact analysis and the enclosure bound (internal).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace cgrasp::detail {

/// Crossing-number test: whether p lies inside the polygon v (either orientation).
inline bool insidePolygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < v[j].x() + (p.y() - v[j].y()) * (v[i].x() - v[j].x()) / (v[i].y() - v[j].y()))
      inside = !inside;
  }
  return inside;
}

}  // namespace cgrasp::detail
