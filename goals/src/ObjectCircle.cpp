#include "cgrasp/goals/ObjectCircle.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

namespace {

ObjectCircle diameterCircle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return {0.5 * (a + b), 0.5 * (a - b).norm()};
}

// Circle through three points; for (nearly) collinear points the circumcircle is
// meaningless and the smallest circle containing all three is the largest pair's.
ObjectCircle circleThrough(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c, double tolerance) {
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double d = 2.0 * cross(ab, ac);
  const double scale = ab.squaredNorm() + ac.squaredNorm();
  if (std::abs(d) > 1e-14 * scale) {
    const Eigen::Vector2d offset((ac.y() * ab.squaredNorm() - ab.y() * ac.squaredNorm()) / d,
                                 (ab.x() * ac.squaredNorm() - ac.x() * ab.squaredNorm()) / d);
    const ObjectCircle circle{a + offset, offset.norm()};
    if (encloses(circle, a, tolerance) && encloses(circle, b, tolerance) &&
        encloses(circle, c, tolerance))
      return circle;
  }
  ObjectCircle best = diameterCircle(a, b);
  for (const ObjectCircle& other : {diameterCircle(a, c), diameterCircle(b, c)}) {
    if (other.radius > best.radius) best = other;
  }
  return best;
}

std::string describe(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

}  // namespace

void requireValidPolygon(const std::vector<Eigen::Vector2d>& polygon, const char* what) {
  const std::string name(what);
  if (polygon.size() < 3) {
    throw InputError(name + ": needs at least 3 vertices, got " + std::to_string(polygon.size()));
  }
  for (size_t i = 0; i < polygon.size(); ++i) {
    if (!polygon[i].allFinite()) {
      throw InputError(name + "[" + std::to_string(i) + "]: vertex " + describe(polygon[i]) +
                       " is not finite");
    }
  }
  // Collinearity against the farthest point from the first keeps the test scale-aware.
  const Eigen::Vector2d& p0 = polygon.front();
  size_t far = 0;
  for (size_t i = 1; i < polygon.size(); ++i) {
    if ((polygon[i] - p0).squaredNorm() > (polygon[far] - p0).squaredNorm()) far = i;
  }
  const Eigen::Vector2d axis = polygon[far] - p0;
  const double span = axis.norm();
  if (!(span > 0.0)) throw InputError(name + ": fewer than 3 distinct vertices (all coincide)");
  double height = 0.0;
  for (const auto& p : polygon) height = std::max(height, std::abs(cross(axis, p - p0)) / span);
  if (!(height > 1e-9 * span)) {
    throw InputError(name + ": degenerate polygon (zero area: fewer than 3 distinct or all " +
                     "collinear vertices)");
  }
}

ObjectCircle minimumEnclosingCircle(const std::vector<Eigen::Vector2d>& polygon) {
  requireValidPolygon(polygon);
  std::vector<Eigen::Vector2d> p(polygon);
  std::mt19937_64 rng(0x5eed);
  std::shuffle(p.begin(), p.end(), rng);
  double extent = 0.0;
  for (const auto& v : p) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  const double tol = 1e-12 * std::max(extent, 1e-300);
  ObjectCircle c{p[0], 0.0};
  for (size_t i = 1; i < p.size(); ++i) {
    if (encloses(c, p[i], tol)) continue;
    c = {p[i], 0.0};
    for (size_t j = 0; j < i; ++j) {
      if (encloses(c, p[j], tol)) continue;
      c = diameterCircle(p[i], p[j]);
      for (size_t k = 0; k < j; ++k) {
        if (!encloses(c, p[k], tol)) c = circleThrough(p[i], p[j], p[k], tol);
      }
    }
  }
  return c;
}

}  // namespace cgrasp
