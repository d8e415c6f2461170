#include <catch2/catch.hpp>
#include <random>

#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

using namespace cgrasp;

TEST_CASE("spatial kinematics equals planar kinematics at phi = 0") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> k(-8.0, 8.0), s(0.1, 0.6);
  for (int trial = 0; trial < 100; ++trial) {
    Configuration q{{k(rng), k(rng), trial % 7 == 0 ? 0.0 : k(rng)}, {s(rng), s(rng), s(rng)}};
    const auto planar = planarTips(q);
    const auto spatial = spatialTips(q);
    for (size_t i = 0; i < planar.size(); ++i) {
      const Eigen::Vector3d p = spatial[i].translation();
      CHECK(std::abs(p.x() - planar[i].point.x()) < 1e-12);
      CHECK(std::abs(p.y()) < 1e-12);
      CHECK(std::abs(p.z() - planar[i].point.y()) < 1e-12);
      const Eigen::Vector3d t = spatial[i].linear().col(2);
      const Eigen::Vector2d t2 = tangentAt(planar[i].heading);
      CHECK(std::abs(t.x() - t2.x()) < 1e-12);
      CHECK(std::abs(t.z() - t2.y()) < 1e-12);
    }
  }
}

TEST_CASE("a half-turn twist mirrors the rest of the arm's bending") {
  // phi_i = pi flips the bending plane: the same as negating every curvature from
  // section i on (and a second half turn flips it back).
  const Configuration twisted = [] {
    Configuration q{{2.0, 3.0, -5.0}, {0.3, 0.4, 0.5}};
    q.phi[1] = M_PI;
    return q;
  }();
  const Configuration mirrored{{2.0, -3.0, 5.0}, {0.3, 0.4, 0.5}};
  const auto a = spatialTips(twisted);
  const auto b = planarTips(mirrored);
  for (size_t i = 0; i < b.size(); ++i) {
    CHECK((a[i].translation() - Eigen::Vector3d(b[i].point.x(), 0.0, b[i].point.y())).norm() <
          1e-12);
  }
}

TEST_CASE("a quarter twist lifts the section off the table") {
  Configuration q{{0.0, 4.0}, {0.2, M_PI / 8}};
  q.phi[1] = M_PI / 2;
  const Eigen::Vector3d tip = spatialTips(q).back().translation();
  // Section 2 bends in the plane rotated a quarter turn about +z: -x becomes -y.
  CHECK(tip.x() == Approx(0.0).margin(1e-12));
  CHECK(tip.y() == Approx(-0.25).margin(1e-12));
  CHECK(tip.z() == Approx(0.2 + 0.25).margin(1e-12));
  CHECK((spatialPointOnSection(q, 1, M_PI / 8) - tip).norm() < 1e-15);
}
