#include "cgrasp/perception/TablePlane.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

namespace cgrasp::perception {

namespace {

/// Least squares over the points selected by `take`, which sees every index once.
template <typename Take>
bool refit(const std::vector<Eigen::Vector3d>& points, Take take, Plane* plane) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  size_t count = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    if (take(i)) {
      sum += points[i];
      ++count;
    }
  }
  if (count < 3) return false;
  const Eigen::Vector3d mean = sum / static_cast<double>(count);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < points.size(); ++i) {
    if (take(i)) {
      const Eigen::Vector3d d = points[i] - mean;
      cov.noalias() += d * d.transpose();
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Collinear points leave two small eigenvalues: no unique plane.
  if (!(eig.eigenvalues()(1) > 1e-12 * std::max(1.0, eig.eigenvalues()(2)))) return false;
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.y() < 0.0) n = -n;
  plane->normal = n.normalized();
  plane->offset = -plane->normal.dot(mean);
  return true;
}

}  // namespace

double Plane::tilt() const {
  return std::acos(std::clamp(normal.y(), -1.0, 1.0));
}

Plane fitPlaneLeastSquares(const std::vector<Eigen::Vector3d>& points) {
  Plane p;
  if (!refit(
          points, [](size_t) { return true; }, &p)) {
    p.normal = Eigen::Vector3d::Constant(std::nan(""));
    p.offset = std::nan("");
  }
  return p;
}

PlaneFit evaluatePlane(const Plane& plane, const std::vector<Eigen::Vector3d>& points,
                       double threshold) {
  PlaneFit fit;
  fit.plane = plane;
  fit.points = static_cast<int>(points.size());
  double sq = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double h = plane.height(p);
    if (std::abs(h) <= threshold) {
      ++fit.inliers;
      sq += h * h;
    }
  }
  fit.rms = fit.inliers > 0 ? std::sqrt(sq / fit.inliers) : 0.0;
  fit.found = fit.inliers >= 3;
  return fit;
}

PlaneFit fitPlaneRansac(const std::vector<Eigen::Vector3d>& points, const RansacOptions& o) {
  PlaneFit fit;
  fit.points = static_cast<int>(points.size());
  const size_t n = points.size();
  if (n < 3) return fit;
  const size_t stride =
      std::max<size_t>(1, n / static_cast<size_t>(std::max(3, o.max_scored_points)));
  std::vector<Eigen::Vector3d> scored;
  scored.reserve(n / stride + 1);
  for (size_t i = 0; i < n; i += stride) scored.push_back(points[i]);
  const size_t m = scored.size();

  // mt19937_64's output sequence is fixed by the standard (the distributions are not), so
  // drawing indices by modulo keeps results identical across standard libraries.
  std::mt19937_64 rng(o.seed);
  const double cos_max_tilt = std::cos(o.max_tilt);
  Plane best;
  size_t best_count = 0;
  int needed = o.max_iterations;
  int it = 0;
  for (; it < needed && it < o.max_iterations; ++it) {
    const size_t a = rng() % m, b = rng() % m, c = rng() % m;
    if (a == b || b == c || a == c) continue;
    Eigen::Vector3d normal = (scored[b] - scored[a]).cross(scored[c] - scored[a]);
    const double len = normal.norm();
    if (!(len > 1e-12)) continue;
    normal /= len;
    if (normal.y() < 0.0) normal = -normal;
    if (normal.y() < cos_max_tilt) continue;
    const double offset = -normal.dot(scored[a]);
    size_t count = 0;
    for (const Eigen::Vector3d& p : scored) {
      count += std::abs(normal.dot(p) + offset) <= o.threshold ? 1 : 0;
    }
    if (count > best_count) {
      best_count = count;
      best.normal = normal;
      best.offset = offset;
      const double w = static_cast<double>(count) / static_cast<double>(m);
      const double all_inliers = w * w * w;
      if (all_inliers >= 1.0) {
        needed = 0;
      } else if (all_inliers > 0.0) {
        const double k = std::log(1.0 - o.confidence) / std::log(1.0 - all_inliers);
        needed = static_cast<int>(std::min<double>(o.max_iterations, std::ceil(k)));
      }
    }
  }
  fit.iterations = it;
  if (best_count < 3 ||
      static_cast<double>(best_count) < o.min_inlier_fraction * static_cast<double>(m)) {
    return fit;
  }
  Plane plane = best;
  for (int round = 0; round < 2; ++round) {
    Plane next;
    const bool ok = refit(
        points, [&](size_t i) { return std::abs(plane.height(points[i])) <= o.threshold; }, &next);
    if (!ok) break;
    plane = next;
  }
  PlaneFit scoredFit = evaluatePlane(plane, points, o.threshold);
  scoredFit.iterations = fit.iterations;
  scoredFit.found =
      plane.normal.y() >= cos_max_tilt && scoredFit.inliers >= 3 &&
      static_cast<double>(scoredFit.inliers) >= o.min_inlier_fraction * static_cast<double>(n);
  return scoredFit;
}

}  // namespace cgrasp::perception
