#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"
#include "support/ReferenceBackbone.h"

using namespace cgrasp;

namespace {
Configuration randomConfiguration(const Arm& arm, std::mt19937& rng) {
  Configuration q(arm.sectionCount());
  for (int i = 0; i < arm.sectionCount(); ++i) {
    const auto& s = arm.section(i);
    q.kappa[i] = std::uniform_real_distribution<double>(s.kappa.min, s.kappa.max)(rng);
    q.length[i] = std::uniform_real_distribution<double>(s.length.min, s.length.max)(rng);
  }
  return q;
}
}  // namespace

TEST_CASE("straight sections lie along +z") {
  const Configuration q{{0.0, 0.0, 0.0}, {0.3, 0.2, 0.5}};
  const auto tips = planarTips(q);
  REQUIRE(tips.size() == 4);
  CHECK(tips[0].point.norm() == 0.0);
  CHECK(tips[1].point.x() == 0.0);
  CHECK(tips[1].point.y() == Approx(0.3).epsilon(1e-15));
  CHECK(tips[3].point.y() == Approx(1.0).epsilon(1e-15));
  CHECK(tips[3].heading == 0.0);
}

TEST_CASE("a quarter circle of positive curvature turns towards -x") {
  const double radius = 0.25;
  const Configuration q{{1.0 / radius}, {M_PI / 2 * radius}};
  const auto tips = planarTips(q);
  CHECK(tips[1].point.x() == Approx(-radius).margin(1e-15));
  CHECK(tips[1].point.y() == Approx(radius).margin(1e-15));
  CHECK(tips[1].heading == Approx(M_PI / 2));
  const SectionCircle c = sectionCircle(tips[0], q.kappa[0]);
  CHECK(c.center.x() == Approx(-radius));
  CHECK(c.center.y() == Approx(0.0).margin(1e-15));
  CHECK(c.radius() == Approx(radius));
}

TEST_CASE("a negative curvature puts the centre on +x") {
  const SectionCircle c = sectionCircle(PlanarPose{}, -4.0);
  CHECK(c.center.x() == Approx(0.25));
  CHECK(c.center.y() == Approx(0.0).margin(1e-15));
}

TEST_CASE("a full circle closes on the base") {
  const double kappa = 3.7;
  const Configuration q{{kappa}, {2 * M_PI / kappa}};
  const auto tips = planarTips(q);
  CHECK(tips[1].point.norm() < 1e-15);
  CHECK(tips[1].heading == Approx(2 * M_PI));
}

TEST_CASE("tiny curvatures are continuous with the straight answer") {
  const double s = 0.5;
  for (double kappa : {1e-12, 1e-10, 1e-8, 1e-6, 1e-5, 1e-4, 1e-3, -1e-7}) {
    const Configuration q{{kappa}, {s}};
    const PlanarPose tip = planarTips(q)[1];
    const test::ReferencePose ref = test::integrateBackbone(q);
    CHECK(std::abs(tip.point.x() - static_cast<double>(ref.x)) < 1e-12);
    CHECK(std::abs(tip.point.y() - static_cast<double>(ref.z)) < 1e-12);
    // Distance to the straight tip is the arc's sagitta-like offset, ~ kappa s^2 / 2.
    const double offset = (tip.point - Eigen::Vector2d(0.0, s)).norm();
    CHECK(offset <= std::abs(kappa) * s * s / 2 * (1 + 1e-6) + 1e-16);
    CHECK(offset >= std::abs(kappa) * s * s / 2 * (1 - 1e-3));
  }
}

TEST_CASE("random configurations agree with integrating the backbone to 1e-9 m") {
  const Arm arm = loadArm("octarm");
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Configuration q = randomConfiguration(arm, rng);
    if (trial % 10 == 0) q.kappa[trial / 10 % 3] = 0.0;  // straight sections too
    const auto tips = planarTips(q);
    for (int i = 0; i < 3; ++i) {
      const test::ReferencePose ref = test::integrateBackbone(q, 400, i, q.length[i]);
      CHECK(std::abs(tips[static_cast<size_t>(i) + 1].point.x() - static_cast<double>(ref.x)) <
            1e-9);
      CHECK(std::abs(tips[static_cast<size_t>(i) + 1].point.y() - static_cast<double>(ref.z)) <
            1e-9);
      CHECK(std::abs(tips[static_cast<size_t>(i) + 1].heading - static_cast<double>(ref.psi)) <
            1e-12);
    }
  }
}

TEST_CASE("backbone samples lie on the section arcs and end at the tips") {
  const Configuration q{{2.0, 3.5, -4.0}, {0.3, 0.35, 0.45}};
  const auto tips = planarTips(q);
  const auto samples = planarBackbone(q, 5);
  REQUIRE(samples.size() == 16);
  for (int i = 0; i < 3; ++i) {
    CHECK((samples[static_cast<size_t>(5 * (i + 1))].point - tips[static_cast<size_t>(i + 1)].point)
              .norm() < 1e-15);
    const SectionCircle c = sectionCircle(tips[static_cast<size_t>(i)], q.kappa[i]);
    for (int k = 1; k <= 5; ++k) {
      const auto& p = samples[static_cast<size_t>(5 * i + k)];
      CHECK((p.point - c.center).norm() == Approx(c.radius()).epsilon(1e-12));
    }
  }
  const auto spaced = planarBackboneAtSpacing(q, 0.01);
  for (size_t k = 1; k < spaced.size(); ++k) {
    CHECK((spaced[k].point - spaced[k - 1].point).norm() <= 0.01 + 1e-12);
  }
  const PlanarPose mid = planarPointOnSection(q, 1, 0.1);
  const test::ReferencePose ref = test::integrateBackbone(q, 400, 1, 0.1);
  CHECK(std::abs(mid.point.x() - static_cast<double>(ref.x)) < 1e-9);
}

TEST_CASE("a polygon's area centroid matches shapes of known centroid and a grid integral") {
  using V = Eigen::Vector2d;
  // A triangle's area centroid is its vertex mean, in either orientation.
  const std::vector<V> triangle{V(0, 0), V(3, 0), V(0, 3)};
  CHECK((areaCentroid(triangle) - V(1, 1)).norm() < 1e-12);
  const std::vector<V> reversed(triangle.rbegin(), triangle.rend());
  CHECK((areaCentroid(reversed) - V(1, 1)).norm() < 1e-12);
  // An L of two unit-height rectangles, [0,3]x[0,1] and [0,1]x[1,3]: area-weighted means.
  const std::vector<V> ell{V(0, 0), V(3, 0), V(3, 1), V(1, 1), V(1, 3), V(0, 3)};
  const V expected = (3.0 * V(1.5, 0.5) + 2.0 * V(0.5, 2.0)) / 5.0;
  CHECK((areaCentroid(ell) - expected).norm() < 1e-12);
  // A vertex mean is not an area centroid: extra vertices along an edge move the mean only.
  const std::vector<V> square{V(0, 0), V(0.1, 0), V(0.2, 0), V(0.3, 0), V(1, 0), V(1, 1), V(0, 1)};
  CHECK((areaCentroid(square) - V(0.5, 0.5)).norm() < 1e-12);
  // A random star-shaped polygon against a midpoint-rule integral over a fine grid.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.3, 1.0);
  std::vector<V> star;
  for (int i = 0; i < 9; ++i) {
    const double a = 2.0 * M_PI * i / 9.0;
    star.push_back(V(0.4, -0.2) + radius(rng) * V(std::cos(a), std::sin(a)));
  }
  auto inside = [&star](const V& p) {  // even-odd crossings of a ray towards +x
    bool in = false;
    for (size_t i = 0, j = star.size() - 1; i < star.size(); j = i++) {
      if ((star[i].y() > p.y()) != (star[j].y() > p.y()) &&
          p.x() < star[j].x() + (p.y() - star[j].y()) * (star[i].x() - star[j].x()) /
                                    (star[i].y() - star[j].y()))
        in = !in;
    }
    return in;
  };
  const int n = 800;
  const double lo = -1.0, step = 2.6 / n;
  V sum = V::Zero();
  double count = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const V p(lo + (i + 0.5) * step, lo + (j + 0.5) * step);
      if (inside(p)) {
        sum += p;
        count += 1.0;
      }
    }
  }
  CHECK((areaCentroid(star) - sum / count).norm() < 2e-3);
  CHECK(count * step * step == Approx(signedArea(star)).epsilon(5e-3));
}
