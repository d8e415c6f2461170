// Independent brute force over section 1's box for cases 1-4: on a dense grid of (kappa1,
// s1), section 2's curvature is found by bisection on the tangency of its circle with the
// object circle, and its length by walking the arc with forward kinematics to where it
// touches the object circle. Every grasp found so must belong to a case the solver reports
// feasible, and lie inside one of that family's cells (the cells are a cover, not a sample).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "GraspCheck.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {

struct BruteGrasp {
  int grasp_case, sheet;
  double k1, s1;
};

// The arc length from `start` along curvature k2 to where the arc touches circle (c, r),
// found as the minimum of the distance to c on a scan refined by golden section; negative
// when it does not touch within `limit`.
double touchLength(const PlanarPose& start, double k2, const ObjectCircle& cir, double limit) {
  auto gap = [&](double s) {
    return (advance(start, k2, s).point - cir.center).norm() - cir.radius;
  };
  const int n = 150;
  double best = 0.0, best_gap = gap(0.0);
  for (int i = 1; i <= n; ++i) {
    const double s = limit * i / n;
    const double g = gap(s);
    if (g < best_gap) {
      best_gap = g;
      best = s;
    }
  }
  double a = std::max(0.0, best - limit / n), b = std::min(limit, best + limit / n);
  for (int it = 0; it < 60; ++it) {
    const double m1 = b - 0.618033988749895 * (b - a), m2 = a + 0.618033988749895 * (b - a);
    (gap(m1) < gap(m2) ? b : a) = gap(m1) < gap(m2) ? m2 : m1;
  }
  const double s = 0.5 * (a + b);
  return std::abs(gap(s)) < 1e-7 ? s : -1.0;
}

std::vector<BruteGrasp> bruteForce(const Arm& arm, const ObjectCircle& cir, double wrap, int n) {
  const SectionSpec& sec1 = arm.section(0);
  const SectionSpec& sec2 = arm.section(1);
  const SectionSpec& sec3 = arm.section(2);
  const double r = cir.radius, margin = 1e-6;
  std::vector<BruteGrasp> out;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double k1 = sec1.kappa.min + sec1.kappa.width() * i / n;
      const double s1 = sec1.length.min + sec1.length.width() * j / n;
      const PlanarPose p1 = advance(PlanarPose{}, k1, s1);
      const Eigen::Vector2d w = cir.center - p1.point, n1 = normalAt(p1.heading);
      if (w.norm() <= r) continue;
      // |k2| |c2 - c| = |n1 - k2 w| against 1 + r |k2| (external) or 1 - r |k2| (internal).
      for (const bool external : {true, false}) {
        auto h = [&](double k2) {
          return (n1 - k2 * w).norm() -
                 (external ? 1.0 + r * std::abs(k2) : 1.0 - r * std::abs(k2));
        };
        const int steps = 60;
        for (int t = 0; t < steps; ++t) {
          double a = sec2.kappa.min + sec2.kappa.width() * t / steps;
          double b = sec2.kappa.min + sec2.kappa.width() * (t + 1) / steps;
          if ((h(a) > 0.0) == (h(b) > 0.0)) continue;
          for (int it = 0; it < 60; ++it) {
            const double m = 0.5 * (a + b);
            ((h(a) > 0.0) == (h(m) > 0.0) ? a : b) = m;
          }
          const double k2 = 0.5 * (a + b);
          if (!(k2 > sec2.kappa.min + margin && k2 < sec2.kappa.max - margin)) continue;
          if (!external && std::abs(k2) * r >= 1.0) continue;  // C2 must contain cir
          // Section 3 turns against section 2 (external) or with it (internal).
          const double k3 = (external == (k2 < 0.0)) ? 1.0 / r : -1.0 / r;
          const double s2 = touchLength(p1, k2, cir, sec2.length.max + 0.01);
          if (!(s2 > sec2.length.min + margin && s2 < sec2.length.max - margin)) continue;
          const bool ext12 = k1 * k2 <= 0.0;
          if (!ext12 && std::abs(k1) > std::abs(k2)) continue;
          if (!sec3.kappa.contains(k3)) continue;
          const double s3_lo = std::max(wrap * test::kPi * r, sec3.length.min);
          const double s3_hi = std::min(2.0 * test::kPi * r, sec3.length.max);
          if (!(s3_lo < s3_hi - margin)) continue;
          const int grasp_case = ext12 ? (external ? 1 : 2) : (external ? 3 : 4);
          out.push_back({grasp_case, k3 < 0.0 ? 0 : 1, k1, s1});  // sheet 0: sigma = +1
        }
      }
    }
  }
  return out;
}

void checkCover(const Arm& arm, std::uint64_t seed, int circles, int* grasps_seen) {
  GraspOptions o;
  o.wrap = 0.5;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < circles; ++t) {
    const ObjectCircle cir{Eigen::Vector2d(-0.8 + 1.6 * u(rng), 0.1 + 0.9 * u(rng)),
                           0.1 + 0.25 * u(rng)};
    const GraspSet set = solveGrasps(arm, cir, o);
    for (const BruteGrasp& b : bruteForce(arm, cir, o.wrap, 60)) {
      ++*grasps_seen;
      INFO("circle " << cir.center.transpose() << " r " << cir.radius << " case " << b.grasp_case
                     << " sheet " << b.sheet << " kappa1 " << b.k1 << " s1 " << b.s1);
      const CaseReport& report = set.report(b.grasp_case);
      INFO(report.reason);
      REQUIRE(report.feasible);
      bool inside = false;
      for (const ParameterCell& cell : report.families.at(0)->cells()) {
        inside |= cell.sheet == b.sheet && b.k1 >= cell.lo[0] - 1e-12 &&
                  b.k1 <= cell.hi[0] + 1e-12 && b.s1 >= cell.lo[1] - 1e-12 &&
                  b.s1 <= cell.hi[1] + 1e-12;
      }
      CHECK(inside);
    }
  }
}

}  // namespace

TEST_CASE("cases 1-4: every brute-force grasp is in a feasible case and inside its cells") {
  int seen = 0;
  checkCover(loadArm("octarm"), 21, 40, &seen);
  checkCover(test::twoWayArm(), 22, 20, &seen);
  CHECK(seen > 200);  // the brute force does find grasps to check
}
