// Independent re-check of a grasping configuration by forward kinematics (CONVENTIONS.md §4).
#pragma once

#include <catch2/catch.hpp>
#include <cmath>

#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::test {

/// The OctArm with section 2 allowed to bend both ways (so cases 1 and 3 exist, and
/// section 2's range contains a straight section).
inline Arm twoWayArm() {
  return parseArm(R"(name: two-way
sections:
  - {kappa: [-1.89, 2.28], length: [0.28, 0.42], radius: 0.045}
  - {kappa: [-4.0, 4.0], length: [0.265, 0.44], radius: 0.035}
  - {kappa: [-4.50, 8.08], length: [0.325, 0.535], radius: 0.025}
)",
                  "two-way");
}

constexpr double kPi = 3.14159265358979323846;

// Centre of the circle a section of curvature kappa lies on, leaving `base`.
inline Eigen::Vector2d centreOf(const PlanarPose& base, double kappa) {
  return base.point + normalAt(base.heading) / kappa;
}

inline void requireOnCircle(const PlanarPose& base, double kappa, const ObjectCircle& c) {
  REQUIRE(std::abs(kappa) > 0.0);
  CHECK((centreOf(base, kappa) - c.center).norm() <= 1e-9);
  CHECK(std::abs(1.0 / std::abs(kappa) - c.radius) <= 1e-9);
}

/// `circles`: {cir} for cases 1-6, {cir1, cir2} for cases 7-10.
inline void requireGrasp(const Arm& arm, const std::vector<ObjectCircle>& circles, double wrap,
                         const GraspConfiguration& g) {
  INFO("case " << g.grasp_case << " kappa " << g.q.kappa.transpose() << " length "
               << g.q.length.transpose());
  const Configuration& q = g.q;
  CHECK(arm.admits(q, 1e-9));
  const auto tips = planarTips(q);
  for (int i = 0; i < 4; ++i)
    CHECK((tips[static_cast<size_t>(i)].point - g.points[static_cast<size_t>(i)]).norm() <= 1e-12);
  const double k1 = q.kappa[0], k2 = q.kappa[1], k3 = q.kappa[2];
  const int c = g.grasp_case;
  const bool ext12 = k1 * k2 <= 0.0;
  if (!ext12) CHECK(std::abs(k1) <= std::abs(k2));  // C1 contains C2
  double on_circle = q.length[2];
  double r3 = 0.0;
  if (c <= 6) {
    const ObjectCircle& cir = circles.at(0);
    requireOnCircle(tips[2], k3, cir);
    r3 = cir.radius;
    if (c <= 4) {
      const bool ext23 = k2 * k3 <= 0.0;
      CHECK(ext12 == (c == 1 || c == 2));
      CHECK(ext23 == (c == 1 || c == 3));
      if (!ext23) CHECK(std::abs(k2) < std::abs(k3));  // C2 contains cir
      if (std::abs(k2) > 1e-6) {                       // explicit circle tangency C2 - cir
        const double d = (centreOf(tips[1], k2) - cir.center).norm();
        const double want =
            ext23 ? 1.0 / std::abs(k2) + cir.radius : 1.0 / std::abs(k2) - cir.radius;
        CHECK(std::abs(d - want) <= 1e-9);
      }
    } else {
      requireOnCircle(tips[1], k2, cir);
      CHECK(ext12 == (c == 5));
      on_circle += q.length[1];
    }
  } else {
    const ObjectCircle& cir1 = circles.at(0);
    const ObjectCircle& cir2 = circles.at(1);
    const bool two_on_1 = c == 7 || c == 9;
    requireOnCircle(tips[1], k2, two_on_1 ? cir1 : cir2);
    requireOnCircle(tips[2], k3, two_on_1 ? cir2 : cir1);
    CHECK(ext12 == (c == 7 || c == 8));
    CHECK(k2 * k3 > 0.0);
    const Eigen::Vector2d d = cir2.center - cir1.center;
    const Eigen::Vector2d v1 = cir1.center + cir1.radius * d / d.norm();
    CHECK((tips[2].point - v1).norm() <= 1e-9);
    r3 = two_on_1 ? cir2.radius : cir1.radius;
  }
  CHECK(on_circle >= wrap * kPi * r3 - 1e-9);
  CHECK(on_circle <= 2.0 * kPi * r3 + 1e-9);
}

}  // namespace cgrasp::test
