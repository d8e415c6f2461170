#include "cgrasp/validity/ConvexDecomposition.h"

#include <cmath>

#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

namespace {

bool convex(const std::vector<Eigen::Vector2d>& p, const std::vector<int>& idx) {
  const size_t n = idx.size();
  for (size_t i = 0; i < n; ++i) {
    if (cross(p[idx[i]], p[idx[(i + 1) % n]], p[idx[(i + 2) % n]]) < 0.0) return false;
  }
  return true;
}

bool inTriangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                const Eigen::Vector2d& p) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

std::vector<std::vector<Eigen::Vector2d>> convexDecomposition(
    const std::vector<Eigen::Vector2d>& p) {
  std::vector<int> all(p.size());
  for (size_t i = 0; i < p.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<std::vector<int>> parts;
  if (convex(p, all)) {
    parts.push_back(all);
  } else {
    std::vector<int> ring = all;
    while (ring.size() > 3) {
      const size_t n = ring.size();
      bool clipped = false;
      for (size_t i = 0; i < n && !clipped; ++i) {
        const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
        if (cross(p[a], p[b], p[c]) <= 0.0) continue;  // reflex or flat: not an ear
        bool empty = true;
        for (int v : ring) {
          if (v == a || v == b || v == c) continue;
          if (p[v] == p[a] || p[v] == p[b] || p[v] == p[c]) continue;
          if (inTriangle(p[a], p[b], p[c], p[v])) {
            empty = false;
            break;
          }
        }
        if (!empty) continue;
        parts.push_back({a, b, c});
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        clipped = true;
      }
      if (!clipped) {
        // Only collinear runs remain (a simple polygon always has an ear otherwise).
        const size_t n2 = ring.size();
        for (size_t i = 0; i < n2; ++i) {
          if (cross(p[ring[(i + n2 - 1) % n2]], p[ring[i]], p[ring[(i + 1) % n2]]) == 0.0) {
            ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
            clipped = true;
            break;
          }
        }
        if (!clipped) break;
      }
    }
    if (ring.size() == 3) parts.push_back(ring);
    // Hertel-Mehlhorn: remove diagonals while the merged part stays convex.
    bool merged = true;
    while (merged) {
      merged = false;
      for (size_t x = 0; x < parts.size() && !merged; ++x) {
        for (size_t y = x + 1; y < parts.size() && !merged; ++y) {
          const std::vector<int>& a = parts[x];
          const std::vector<int>& b = parts[y];
          for (size_t ia = 0; ia < a.size() && !merged; ++ia) {
            const int u = a[ia], v = a[(ia + 1) % a.size()];
            for (size_t jb = 0; jb < b.size(); ++jb) {
              if (b[jb] != v || b[(jb + 1) % b.size()] != u) continue;
              std::vector<int> joined;
              for (size_t k = 0; k < a.size(); ++k) joined.push_back(a[(ia + 1 + k) % a.size()]);
              for (size_t k = 2; k < b.size(); ++k) joined.push_back(b[(jb + k) % b.size()]);
              if (convex(p, joined)) {
                parts[x] = joined;
                parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(y));
                merged = true;
              }
              break;
            }
          }
        }
      }
    }
  }
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (const auto& part : parts) {
    std::vector<Eigen::Vector2d> poly;
    for (int i : part) poly.push_back(p[static_cast<size_t>(i)]);
    out.push_back(std::move(poly));
  }
  return out;
}

}  // namespace cgrasp
