// Independent forward brute force for cases 1-4: every problem is built from a random
// configuration of the arm (so it has a solution), and the solver must report the case
// feasible every time. The construction uses forward kinematics only.
#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "GraspCheck.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {

double draw(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// Runs forward-built problems until each expected case has `trials` of them: kappa2 drawn from
// [k2lo, k2hi], section 3 on the circle of curvature kappa3 = +1/r through the section-2 tip
// (centre p2 + n2 r). Returns the misses as text (empty: none).
std::string forwardMisses(const Arm& arm, double k2lo, double k2hi, int trials, std::uint64_t seed,
                          int* counted) {
  GraspOptions o;
  o.wrap = 0.5;
  std::mt19937_64 rng(seed);
  std::ostringstream misses;
  int done = 0, missed = 0, per_case[5] = {0, 0, 0, 0, 0};
  const Range& s3 = arm.section(2).length;
  const double rmin = 1.0 / arm.section(2).kappa.max;
  const double rmax_wrap = s3.max / (o.wrap * test::kPi);
  auto enough = [&] {
    const bool positive = k2hi > 0.0, negative = k2lo < 0.0;
    return (!positive || (per_case[2] >= trials && per_case[4] >= trials)) &&
           (!negative || (per_case[1] >= trials && per_case[3] >= trials));
  };
  while (!enough()) {
    const double k1 = draw(rng, arm.section(0).kappa.min, arm.section(0).kappa.max);
    const double s1 = draw(rng, arm.section(0).length.min, arm.section(0).length.max);
    const double k2 = draw(rng, k2lo, k2hi);
    const double s2 = draw(rng, arm.section(1).length.min, arm.section(1).length.max);
    const bool internal23 = k2 > 0.0;  // kappa3 > 0
    double rmax = rmax_wrap;
    if (internal23) rmax = std::min(rmax, 1.0 / k2);  // C2 contains cir
    // Section 3 must be able to lie on it: a pi r <= s3 max, 2 pi r >= s3 min.
    const double rlo = std::max(rmin, s3.min / (2.0 * test::kPi));
    if (!(rlo < rmax)) continue;
    const double r = draw(rng, rlo, rmax);
    const bool external12 = k1 * k2 <= 0.0;
    if (!external12 && std::abs(k1) > std::abs(k2)) continue;  // C2 contains C1: no case
    const int expected = external12 ? (internal23 ? 2 : 1) : (internal23 ? 4 : 3);
    const Configuration q({k1, k2, 1.0 / r}, {s1, s2, 0.5 * (s3.min + s3.max)});
    const auto tips = planarTips(q);
    const ObjectCircle cir{tips[2].point + normalAt(tips[2].heading) * r, r};
    ++done;
    ++per_case[expected];
    const GraspSet set = solveGrasps(arm, cir, o);
    if (!set.report(expected).feasible) {
      if (++missed <= 5) {
        misses.precision(17);
        misses << "case " << expected << ": circle (" << cir.center.x() << ", " << cir.center.y()
               << ") r " << r << " from kappa1 " << k1 << " s1 " << s1 << " kappa2 " << k2 << " s2 "
               << s2 << "\n";
      }
    }
  }
  *counted = done;
  if (missed > 0) misses << missed << " of " << done << " missed\n";
  return misses.str();
}

}  // namespace

TEST_CASE("forward brute force: OctArm cases 2 and 4 are never missed") {
  const Arm arm = loadArm("octarm");
  int n = 0;
  const std::string misses =
      forwardMisses(arm, arm.section(1).kappa.min, arm.section(1).kappa.max, 2000, 11, &n);
  INFO(misses);
  CHECK(n >= 4000);
  CHECK(misses.empty());
}

TEST_CASE("forward brute force: cases 1 and 3 with section 2 bending both ways") {
  const Arm arm = test::twoWayArm();
  int n = 0;
  const std::string misses = forwardMisses(arm, -4.0, 0.0, 2000, 12, &n);
  INFO(misses);
  CHECK(n >= 4000);
  CHECK(misses.empty());
  // And cases 2 and 4 on the same arm, kappa2 > 0 (through 0: small curvatures included).
  const std::string more = forwardMisses(arm, 0.0, 4.0, 1000, 13, &n);
  INFO(more);
  CHECK(more.empty());
}

TEST_CASE("forward brute force: the reported misses of the (kappa1, s1) grid") {
  // Case 4 problems from the issue (wrap 0.5) that a grid over (kappa1, s1) missed.
  const Arm arm = loadArm("octarm");
  GraspOptions o;
  o.wrap = 0.5;
  const ObjectCircle problems[] = {
      {Eigen::Vector2d(-0.2826816640823318, 0.25615950641069696), 0.21180712566026685},
      {Eigen::Vector2d(-0.30294366063876743, 0.15093398412986947), 0.26552853519052655},
      {Eigen::Vector2d(-0.34281650995044444, 0.3085635886340836), 0.29146575564572275}};
  for (const ObjectCircle& cir : problems) {
    const GraspSet set = solveGrasps(arm, cir, o);
    const CaseReport& report = set.report(4);
    INFO("circle " << cir.center.transpose() << " r " << cir.radius << ": " << report.reason);
    REQUIRE(report.feasible);
    for (const auto& f : report.families) {
      for (const auto& g : f->enumerate(8)) test::requireGrasp(arm, set.circles, o.wrap, g);
    }
  }
}
