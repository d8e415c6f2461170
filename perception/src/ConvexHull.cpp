#include "cgrasp/perception/ConvexHull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cgrasp::perception {

namespace {
double pointOutlineDistance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    best = std::min(best, pointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
  }
  return best;
}
}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const size_t n = points.size();
  if (n < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * n);
  size_t k = 0;
  // Lower chain, then upper; "<= 0" pops collinear points so no vertex is redundant.
  for (size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = n - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

std::vector<Eigen::Vector2d> simplifyConvexPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                                   double tolerance, int min_vertices) {
  const size_t n = polygon.size();
  const size_t keep_at_least = static_cast<size_t>(std::max(3, min_vertices));
  if (n <= keep_at_least || !(tolerance > 0.0)) return polygon;
  // kept[i]: original indices still present, in order. Removing kept vertex j replaces the
  // chain between its neighbours by one chord; its cost is the farthest original vertex on
  // that chain from the chord, which bounds the Hausdorff distance for a convex outline.
  std::vector<size_t> kept(n);
  for (size_t i = 0; i < n; ++i) kept[i] = i;
  auto cost = [&](size_t j) {
    const size_t m = kept.size();
    const size_t prev = kept[(j + m - 1) % m], next = kept[(j + 1) % m];
    double worst = 0.0;
    for (size_t i = (prev + 1) % n; i != next; i = (i + 1) % n) {
      worst = std::max(worst, pointSegmentDistance(polygon[i], polygon[prev], polygon[next]));
    }
    return worst;
  };
  // A removal changes only its two neighbours' chains, so only their costs are recomputed.
  std::vector<double> costs(n);
  for (size_t j = 0; j < n; ++j) costs[j] = cost(j);
  while (kept.size() > keep_at_least) {
    const size_t best =
        static_cast<size_t>(std::min_element(costs.begin(), costs.end()) - costs.begin());
    if (!(costs[best] <= tolerance)) break;
    kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(best));
    costs.erase(costs.begin() + static_cast<std::ptrdiff_t>(best));
    const size_t m = kept.size();
    const size_t before = (best + m - 1) % m, after = best % m;
    costs[before] = cost(before);
    costs[after] = cost(after);
  }
  std::vector<Eigen::Vector2d> out;
  out.reserve(kept.size());
  for (size_t i : kept) out.push_back(polygon[i]);
  return out;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  return std::sqrt(squaredSegmentDistance(p, a, b));
}

double hausdorffDistance(const std::vector<Eigen::Vector2d>& a,
                         const std::vector<Eigen::Vector2d>& b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  // The farthest point of one outline from the other may lie inside an edge (where two
  // edges of the other are equidistant), so edges are sampled, not just vertices.
  auto directed = [](const std::vector<Eigen::Vector2d>& from,
                     const std::vector<Eigen::Vector2d>& to) {
    double worst = 0.0;
    for (size_t i = 0; i < from.size(); ++i) {
      const Eigen::Vector2d& p = from[i];
      const Eigen::Vector2d& q = from[(i + 1) % from.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil((q - p).norm() / 5e-4)));
      for (int s = 0; s < steps; ++s) {
        worst = std::max(worst,
                         pointOutlineDistance(p + (q - p) * (static_cast<double>(s) / steps), to));
      }
    }
    return worst;
  };
  return std::max(directed(a, b), directed(b, a));
}

}  // namespace cgrasp::perception
