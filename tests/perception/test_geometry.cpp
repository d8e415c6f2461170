#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cgrasp/perception/ConvexHull.h"
#include "cgrasp/perception/TablePlane.h"

using namespace cgrasp::perception;
using Eigen::Vector2d;
using Eigen::Vector3d;

TEST_CASE("Convex hull: counter-clockwise, no interior, collinear or repeated points") {
  std::vector<Vector2d> pts = {{0, 0},   {1, 0},   {1, 1}, {0, 1},     {0.5, 0.5},
                               {0.5, 0}, {1, 0.5}, {0, 0}, {0.2, 0.9}, {1, 1}};
  const auto hull = convexHull(pts);
  REQUIRE(hull.size() == 4);
  CHECK(hull[0] == Vector2d(0, 0));
  CHECK(hull[1] == Vector2d(1, 0));
  CHECK(hull[2] == Vector2d(1, 1));
  CHECK(hull[3] == Vector2d(0, 1));
  CHECK(signedArea(hull) == Approx(1.0));

  CHECK(convexHull({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).size() == 2);  // collinear: degenerate
  CHECK(convexHull({{1, 1}, {1, 1}}).size() == 1);
  CHECK(convexHull({}).empty());

  // Random points in a disc: every point inside or on the hull, every turn strictly left.
  std::mt19937_64 rng(3);
  std::vector<Vector2d> cloud;
  for (int i = 0; i < 2000; ++i) {
    const double a = static_cast<double>(rng() % 100000) * 6.283185307179586e-5;
    const double r = std::sqrt(static_cast<double>(rng() % 100000) * 1e-5);
    cloud.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const auto h = convexHull(cloud);
  REQUIRE(h.size() >= 3);
  for (size_t i = 0; i < h.size(); ++i) {
    const Vector2d e = h[(i + 1) % h.size()] - h[i];
    const Vector2d f = h[(i + 2) % h.size()] - h[(i + 1) % h.size()];
    CHECK(e.x() * f.y() - e.y() * f.x() > 0.0);
    for (const Vector2d& p : cloud) {
      const Vector2d w = p - h[i];
      REQUIRE(e.x() * w.y() - e.y() * w.x() >= -1e-15);
    }
  }
}

TEST_CASE("Simplification keeps every removed vertex within the tolerance") {
  std::vector<Vector2d> circle;
  for (int i = 0; i < 360; ++i) {
    const double a = i * 3.141592653589793 / 180.0;
    circle.emplace_back(0.1 * std::cos(a), 0.1 * std::sin(a));
  }
  for (double tol : {0.0005, 0.002, 0.01}) {
    const auto s = simplifyConvexPolygon(circle, tol);
    CHECK(s.size() < circle.size());
    CHECK(s.size() >= 3);
    CHECK(hausdorffDistance(s, circle) <= tol + 1e-9);
    // A chord of sagitta tol spans 2*acos(1 - tol/r); the greedy removal may not reach the
    // optimum but must come within a factor of two of it.
    const double optimum = 3.141592653589793 / std::acos(1.0 - tol / 0.1);
    CHECK(static_cast<double>(s.size()) <= 2.0 * optimum + 1.0);
  }
  // Nothing to remove from a square at any tolerance below its size; never below 3 vertices.
  const std::vector<Vector2d> square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(simplifyConvexPolygon(square, 0.1).size() == 4);
  CHECK(simplifyConvexPolygon(square, 10.0).size() == 3);
  CHECK(simplifyConvexPolygon(circle, 0.0).size() == circle.size());
}

TEST_CASE("Hausdorff distance between outlines") {
  const std::vector<Vector2d> a = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<Vector2d> b = {{0, 0}, {1.1, 0}, {1.1, 1}, {0, 1}};
  CHECK(hausdorffDistance(a, b) == Approx(0.1).margin(1e-9));
  CHECK(hausdorffDistance(a, a) == 0.0);
  // The farthest point can lie inside an edge: a long thin triangle against its base.
  const std::vector<Vector2d> t = {{0, 0}, {2, 0}, {1, 0.3}};
  const std::vector<Vector2d> base = {{0, 0}, {2, 0}, {1, 0.001}};
  CHECK(hausdorffDistance(t, base) == Approx(0.299).margin(1e-3));
}

namespace {
std::vector<Vector3d> tableCloud(const Vector3d& normal, double offset, double noise,
                                 double outlier_fraction, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const Vector3d n = normal.normalized();
  const Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  std::vector<Vector3d> pts;
  for (int i = 0; i < 20000; ++i) {
    if (uni(rng) * 0.5 + 0.5 < outlier_fraction) {
      // Objects and clutter: up to 30 cm above the table, plus a vertical wall.
      if (i % 2) {
        pts.push_back(Vector3d(uni(rng), 0.3 * (uni(rng) * 0.5 + 0.5), uni(rng) + 1.0) -
                      offset * n);
      } else {
        pts.emplace_back(1.2, uni(rng), uni(rng));
      }
    } else {
      pts.push_back(uni(rng) * e1 + uni(rng) * e2 - offset * n + noise * gauss(rng) * n);
    }
  }
  return pts;
}
}  // namespace

TEST_CASE("RANSAC finds a tilted, offset table among clutter, deterministically") {
  const Vector3d normal = Vector3d(0.05, 1.0, -0.08).normalized();
  const auto pts = tableCloud(normal, 0.02, 0.002, 0.45, 11);
  RansacOptions o;
  const PlaneFit fit = fitPlaneRansac(pts, o);
  REQUIRE(fit.found);
  CHECK(std::acos(fit.plane.normal.dot(normal)) < 0.005);
  CHECK(fit.plane.offset == Approx(0.02).margin(0.001));
  CHECK(fit.rms == Approx(0.002).margin(0.0006));
  CHECK(fit.inliers > 9000);
  CHECK(fit.iterations <= o.max_iterations);

  const PlaneFit again = fitPlaneRansac(pts, o);
  CHECK(again.plane.normal == fit.plane.normal);
  CHECK(again.plane.offset == fit.plane.offset);

  // The tilt limit rejects a table that is not roughly horizontal.
  const auto wall = tableCloud(Vector3d(1.0, 0.2, 0.0), 0.0, 0.001, 0.0, 5);
  CHECK_FALSE(fitPlaneRansac(wall, o).found);
  CHECK_FALSE(fitPlaneRansac({Vector3d(0, 0, 0), Vector3d(1, 0, 0)}, o).found);
}

TEST_CASE("Least squares plane and plane evaluation") {
  std::vector<Vector3d> pts = {{0, 0.1, 0}, {1, 0.1, 0}, {0, 0.1, 1}, {1, 0.1, 1}};
  const Plane p = fitPlaneLeastSquares(pts);
  CHECK(p.normal.y() == Approx(1.0));
  CHECK(p.offset == Approx(-0.1));
  CHECK(p.tilt() == Approx(0.0).margin(1e-7));
  const PlaneFit f = evaluatePlane(Plane{}, pts, 0.05);
  CHECK(f.inliers == 0);
  CHECK_FALSE(f.found);
  CHECK(evaluatePlane(Plane{}, pts, 0.15).inliers == 4);
}
