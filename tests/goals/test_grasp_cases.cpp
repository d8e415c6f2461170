#include <catch2/catch.hpp>
#include <limits>
#include <random>
#include <set>

#include "GraspCheck.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;
using cgrasp::test::centreOf;
using cgrasp::test::requireGrasp;
using V = Eigen::Vector2d;

namespace {

// An arm whose ranges contain 0 in every section (straight sections possible).
Arm straightArm() {
  return parseArm(R"(name: straight
sections:
  - {kappa: [-2.0, 2.0], length: [0.28, 0.42], radius: 0.04}
  - {kappa: [-3.0, 4.0], length: [0.25, 0.45], radius: 0.03}
  - {kappa: [-8.0, 9.0], length: [0.30, 0.55], radius: 0.02}
)",
                  "straight");
}

double uniform(std::mt19937& rng, const Range& r) {
  return std::uniform_real_distribution<double>(r.min, r.max)(rng);
}

// The sign pattern of CONVENTIONS.md §4 for a forward-built configuration.
int caseOfPattern(const Configuration& q) {
  const double k1 = q.kappa[0], k2 = q.kappa[1], k3 = q.kappa[2];
  const bool e12 = k1 * k2 <= 0.0, e23 = k2 * k3 <= 0.0;
  if (!e12 && std::abs(k1) > std::abs(k2)) return 0;
  if (!e23 && std::abs(k2) >= std::abs(k3)) return 0;
  return e12 ? (e23 ? 1 : 2) : (e23 ? 3 : 4);
}

// The tangent pair a case-7 configuration wraps (families 1-D over s3).
GraspSet pairProblem() {
  const Arm arm = loadArm("octarm");
  const Configuration q{{-1.0, 3.5, 6.0}, {0.35, 0.35, 0.45}};
  const auto tips = planarTips(q);
  const ObjectCircle a{centreOf(tips[1], 3.5), 1.0 / 3.5}, b{centreOf(tips[2], 6.0), 1.0 / 6.0};
  GraspOptions o;
  o.wrap = 1.0;
  return solveGrasps(arm, a, b, o);
}

void requireAllConfigurationsValid(const Arm& arm, const GraspSet& set) {
  for (const auto& report : set.cases) {
    CHECK(report.feasible == !report.families.empty());
    if (!report.feasible) CHECK(!report.reason.empty());
    std::mt19937_64 rng(3);
    for (const auto& f : report.families) {
      std::vector<ObjectCircle> circles = set.circles;
      std::vector<GraspConfiguration> gs = f->enumerate(8);
      CHECK(!gs.empty());
      GraspConfiguration g;
      for (int i = 0; i < 20; ++i) {
        if (f->sample(rng, &g)) gs.push_back(g);
      }
      for (const auto& c : gs) {
        CHECK(c.grasp_case == report.grasp_case);
        requireGrasp(arm, circles, set.wrap, c);
      }
    }
  }
}

bool sameConfiguration(const Configuration& a, const Configuration& b, double tol) {
  return (a.kappa - b.kappa).cwiseAbs().maxCoeff() <= tol &&
         (a.length - b.length).cwiseAbs().maxCoeff() <= tol;
}

}  // namespace

TEST_CASE("cases 1-4 built forward are found, and the family reproduces the configuration") {
  GraspOptions o;
  o.wrap = 0.5;
  for (const Arm& arm : {loadArm("octarm"), straightArm()}) {
    std::mt19937 rng(5);
    int found[5] = {0, 0, 0, 0, 0};
    for (int trial = 0; trial < 4000 && *std::min_element(found + 1, found + 5) < 6; ++trial) {
      Configuration q(3);
      for (int i = 0; i < 3; ++i) {
        q.kappa[i] = uniform(rng, arm.section(i).kappa);
        q.length[i] = uniform(rng, arm.section(i).length);
      }
      if (trial % 7 == 0 && arm.section(0).kappa.contains(0.0)) q.kappa[0] = 0.0;
      if (trial % 5 == 0 && arm.section(1).kappa.contains(0.0)) q.kappa[1] = 0.0;
      const int c = caseOfPattern(q);
      if (c == 0 || found[c] >= 6) continue;
      const double r = 1.0 / std::abs(q.kappa[2]);
      if (q.length[2] < o.wrap * test::kPi * r || q.length[2] > 2.0 * test::kPi * r) continue;
      const auto tips = planarTips(q);
      const ObjectCircle cir{centreOf(tips[2], q.kappa[2]), r};
      const GraspSet set = solveGrasps(arm, cir, o);
      INFO(arm.name() << " case " << c << " q " << q.kappa.transpose() << " / "
                      << q.length.transpose());
      const CaseReport& report = set.report(c);
      REQUIRE(report.feasible);
      REQUIRE(report.families.size() == 1);
      GraspConfiguration g;
      const double params[3] = {q.kappa[0], q.length[0], q.length[2]};
      const int sheet = q.kappa[2] < 0.0 ? 0 : 1;
      REQUIRE(report.families[0]->evaluate(sheet, params, &g));
      CHECK(sameConfiguration(g.q, q, 1e-9));
      requireGrasp(arm, set.circles, o.wrap, g);
      requireAllConfigurationsValid(arm, set);
      ++found[c];
    }
    for (int c = 1; c <= 4; ++c) {
      INFO(arm.name() << " case " << c);
      CHECK(found[c] >= 6);
    }
  }
}

TEST_CASE("straight sections are exact: kappa1 = kappa2 = 0") {
  const Arm arm = straightArm();
  const Configuration q{{0.0, 0.0, -5.0}, {0.35, 0.30, 0.50}};
  const auto tips = planarTips(q);
  const ObjectCircle cir{centreOf(tips[2], q.kappa[2]), 0.2};
  GraspOptions o;
  o.wrap = 0.5;
  const GraspSet set = solveGrasps(arm, cir, o);
  const auto& report = set.report(1);
  REQUIRE(report.feasible);
  GraspConfiguration g;
  const double params[3] = {0.0, 0.35, 0.5};
  REQUIRE(report.families[0]->evaluate(0, params, &g));
  CHECK(std::abs(g.q.kappa[1]) <= 1e-12);
  CHECK(std::abs(g.q.length[1] - 0.30) <= 1e-12);
  requireGrasp(arm, set.circles, o.wrap, g);
}

TEST_CASE("cases 5-6 built forward return that circle solution") {
  GraspOptions o;
  o.wrap = 1.0;
  for (const Arm& arm : {loadArm("octarm"), straightArm()}) {
    std::mt19937 rng(9);
    int found[2] = {0, 0};
    for (int trial = 0; trial < 4000 && std::min(found[0], found[1]) < 6; ++trial) {
      Configuration q(3);
      for (int i = 0; i < 3; ++i) q.length[i] = uniform(rng, arm.section(i).length);
      q.kappa[0] = uniform(rng, arm.section(0).kappa);
      q.kappa[1] = uniform(rng, arm.section(1).kappa);
      q.kappa[2] = q.kappa[1];
      if (!arm.admits(q) || std::abs(q.kappa[1]) < 1e-3) continue;
      const double r = 1.0 / std::abs(q.kappa[1]);
      const double on = q.length[1] + q.length[2];
      if (on < o.wrap * test::kPi * r || on > 2.0 * test::kPi * r) continue;
      const bool external = q.kappa[0] * q.kappa[1] <= 0.0;
      if (!external && std::abs(q.kappa[0]) > std::abs(q.kappa[1])) continue;
      const int c = external ? 5 : 6;
      if (found[c - 5] >= 6) continue;
      const auto tips = planarTips(q);
      const ObjectCircle cir{centreOf(tips[1], q.kappa[1]), r};
      const GraspSet set = solveGrasps(arm, cir, o);
      INFO(arm.name() << " case " << c << " q " << q.kappa.transpose() << " / "
                      << q.length.transpose());
      const CaseReport& report = set.report(c);
      REQUIRE(report.feasible);
      bool matched = false;
      for (const auto& f : report.families) {
        GraspConfiguration g;
        const double params[2] = {q.length[1], q.length[2]};
        if (f->evaluate(0, params, &g) && sameConfiguration(g.q, q, 1e-9)) {
          matched = true;
          requireGrasp(arm, set.circles, o.wrap, g);
        }
      }
      CHECK(matched);
      requireAllConfigurationsValid(arm, set);
      ++found[c - 5];
    }
    CHECK(found[0] >= 6);
    CHECK(found[1] >= 6);
  }
}

TEST_CASE("cases 7-10 built forward return that configuration") {
  GraspOptions o;
  o.wrap = 0.5;
  for (const Arm& arm : {loadArm("octarm"), straightArm()}) {
    std::mt19937 rng(13);
    int found[4] = {0, 0, 0, 0};
    for (int trial = 0; trial < 20000 && *std::min_element(found, found + 4) < 5; ++trial) {
      Configuration q(3);
      for (int i = 0; i < 3; ++i) {
        q.kappa[i] = uniform(rng, arm.section(i).kappa);
        q.length[i] = uniform(rng, arm.section(i).length);
      }
      if (q.kappa[1] * q.kappa[2] <= 0.0 || std::abs(q.kappa[1]) < 1e-3) continue;
      const bool external = q.kappa[0] * q.kappa[1] <= 0.0;
      if (!external && std::abs(q.kappa[0]) > std::abs(q.kappa[1])) continue;
      const bool two_on_cir1 = std::abs(q.kappa[1]) < std::abs(q.kappa[2]);
      const int c = external ? (two_on_cir1 ? 7 : 8) : (two_on_cir1 ? 9 : 10);
      if (found[c - 7] >= 5) continue;
      const double r3 = 1.0 / std::abs(q.kappa[2]);
      if (q.length[2] < o.wrap * test::kPi * r3 || q.length[2] > 2.0 * test::kPi * r3) continue;
      const double r2 = 1.0 / std::abs(q.kappa[1]);
      if (q.length[1] > 2.0 * test::kPi * r2 * 0.999) continue;
      const auto tips = planarTips(q);
      const ObjectCircle a{centreOf(tips[1], q.kappa[1]), r2};
      const ObjectCircle b{centreOf(tips[2], q.kappa[2]), r3};
      const ObjectCircle& cir1 = two_on_cir1 ? a : b;
      const ObjectCircle& cir2 = two_on_cir1 ? b : a;
      const GraspSet set = solveGrasps(arm, cir1, cir2, o);
      INFO(arm.name() << " case " << c << " q " << q.kappa.transpose() << " / "
                      << q.length.transpose());
      const CaseReport& report = set.report(c);
      REQUIRE(report.feasible);
      bool matched = false;
      for (const auto& f : report.families) {
        GraspConfiguration g;
        const double params[1] = {q.length[2]};
        if (f->evaluate(0, params, &g) && sameConfiguration(g.q, q, 1e-9)) {
          matched = true;
          requireGrasp(arm, set.circles, o.wrap, g);
          CHECK((g.tangent_points[1] - tips[2].point).norm() <= 1e-9);
        }
      }
      CHECK(matched);
      requireAllConfigurationsValid(arm, set);
      ++found[c - 7];
    }
    for (int c = 0; c < 4; ++c) CHECK(found[c] >= 5);
  }
}

TEST_CASE("infeasible problems are reported with reasons") {
  const Arm arm = loadArm("octarm");
  SECTION("far away") {
    const GraspSet set = solveGrasps(arm, ObjectCircle{V(3.0, 3.0), 0.2});
    CHECK_FALSE(set.anyFeasible());
    REQUIRE(set.cases.size() == 6);
    for (const auto& c : set.cases) CHECK(!c.reason.empty());
    CHECK_THAT(set.report(5).reason, Catch::Contains("out of reach"));
  }
  SECTION("around the base") {
    const GraspSet set = solveGrasps(arm, ObjectCircle{V(0.0, 0.1), 0.5});
    CHECK_FALSE(set.anyFeasible());
    CHECK_THAT(set.report(5).reason, Catch::Contains("base lies inside"));
  }
  SECTION("too small to wrap: curvature out of range") {
    const GraspSet set = solveGrasps(arm, ObjectCircle{V(0.2, 0.6), 0.01});
    CHECK_FALSE(set.anyFeasible());
    CHECK_THAT(set.report(1).reason, Catch::Contains("curvature out of range"));
  }
  SECTION("wrap too short and too long") {
    GraspOptions o;
    o.wrap = 2.0;  // a full turn of a 0.2 m circle is 1.26 m, longer than section 3
    CHECK_THAT(solveGrasps(arm, ObjectCircle{V(0.3, 0.6), 0.2}, o).report(1).reason,
               Catch::Contains("wrap too short"));
    const Arm long_tip = parseArm(R"(sections:
  - {kappa: [-2.0, 2.0], length: [0.28, 0.42], radius: 0.04}
  - {kappa: [-3.0, 4.0], length: [0.25, 0.45], radius: 0.03}
  - {kappa: [-20.0, 20.0], length: [0.50, 0.60], radius: 0.02}
)",
                                  "long");
    CHECK_THAT(solveGrasps(long_tip, ObjectCircle{V(0.3, 0.6), 0.07}).report(1).reason,
               Catch::Contains("wrap too long"));
  }
  SECTION("the pair equivalents") {
    const ObjectCircle cir1{V(3.0, 3.0), 0.3}, cir2{V(3.1, 3.0), 0.2};
    const GraspSet set = solveGrasps(arm, cir1, cir2);
    REQUIRE(set.cases.size() == 4);
    CHECK_FALSE(set.anyFeasible());
    for (const auto& c : set.cases) CHECK(!c.reason.empty());
  }
}

TEST_CASE("bad grasp inputs are input errors") {
  const Arm arm = loadArm("octarm");
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0.2, 0.5), 0.0}), InputError);
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0.2, 0.5), -1.0}), InputError);
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(std::nan(""), 0.5), 0.1}), InputError);
  GraspOptions o;
  o.wrap = 0.0;
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0.2, 0.5), 0.1}, o), InputError);
  o.wrap = 2.5;
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0.2, 0.5), 0.1}, o), InputError);
  // Not internally tangent: apart, crossing, equal, concentric.
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0, 1), 0.3}, ObjectCircle{V(0.2, 1), 0.2}),
                  InputError);
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0, 1), 0.3}, ObjectCircle{V(0, 1), 0.2}),
                  InputError);
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0, 1), 0.3}, ObjectCircle{V(0, 1), 0.3}),
                  InputError);
  CHECK_THROWS_AS(solveGrasps(arm, ObjectCircle{V(0, 1), 0.2}, ObjectCircle{V(0.1, 1), 0.3}),
                  InputError);
  CHECK_NOTHROW(solveGrasps(arm, ObjectCircle{V(0, 1), 0.3}, ObjectCircle{V(0.1, 1), 0.2}));
  CHECK_THROWS_AS(solveGrasps(arm, std::vector<V>{V(0, 0), V(1, 1), V(2, 2)}), InputError);
}

TEST_CASE("a polygon gives cases 1-6 on its enclosing circle and 7-10 on its pairs") {
  const Arm arm = loadArm("octarm");
  const std::vector<V> polygon{V(0.20, 0.55), V(0.42, 0.50), V(0.36, 0.62), V(0.30, 0.70)};
  std::vector<TangentPair> pairs;
  GraspOptions o;
  o.wrap = 0.5;
  const GraspSet set = solveGrasps(arm, polygon, o, &pairs);
  REQUIRE(set.cases.size() == 10);
  CHECK(set.circles.size() == 1 + pairs.size());
  for (int c = 1; c <= 10; ++c) CHECK(set.report(c).grasp_case == c);
  for (int c = 7; c <= 10; ++c) {
    for (const auto& f : set.report(c).families) {
      const GraspConfiguration g = f->representative();
      REQUIRE(g.pair >= 0);
      const TangentPair& p = pairs[static_cast<size_t>(g.pair)];
      requireGrasp(arm, {p.cir1, p.cir2}, o.wrap, g);
    }
  }
}

TEST_CASE("sampling is uniform over a family's parameters") {
  // Case 7-10 families are 1-D over s3: the sample mean sits mid-interval.
  const GraspSet set = pairProblem();
  const auto& f = set.report(7).families.at(0);
  const ParameterCell& cell = f->cells().at(0);
  std::mt19937_64 rng(1);
  double sum = 0.0;
  const int n = 20000;
  GraspConfiguration g;
  for (int i = 0; i < n; ++i) {
    REQUIRE(f->sample(rng, &g));
    sum += g.q.length[2];
  }
  CHECK(sum / n ==
        Approx(0.5 * (cell.lo[0] + cell.hi[0])).margin(0.01 * (cell.hi[0] - cell.lo[0])));
}

namespace {

bool sameGrasp(const GraspConfiguration& a, const GraspConfiguration& b) {
  bool same = a.grasp_case == b.grasp_case && a.pair == b.pair &&
              a.tangent_count == b.tangent_count && a.wrap_direction == b.wrap_direction &&
              a.q.kappa == b.q.kappa && a.q.length == b.q.length && a.q.phi == b.q.phi;
  for (size_t i = 0; i < a.points.size(); ++i) same = same && a.points[i] == b.points[i];
  for (size_t i = 0; i < a.tangent_points.size(); ++i)
    same = same && a.tangent_points[i] == b.tangent_points[i];
  return same;
}

// The spread GraspFamily::enumerate documents, rebuilt from the public sampler: the
// representative, then per_pick x k + extra draws of 16 tries each from a generator seeded
// with `seed`; then greedy farthest-point picks in (kappa, length) scaled by their ranges.
void requireSpreadAsDocumented(const GraspFamily& f, int k, std::uint64_t seed) {
  const int per_pick = 2, extra = 4;
  std::vector<GraspConfiguration> candidates{f.representative()};
  std::mt19937_64 rng(seed);
  GraspConfiguration g;
  for (int i = 0; i < per_pick * k + extra; ++i) {
    if (f.sample(rng, &g, 16)) candidates.push_back(g);
  }
  const int n = candidates.front().q.sections();
  std::vector<Eigen::VectorXd> points;
  for (const auto& c : candidates) {
    Eigen::VectorXd p(2 * n);
    p << c.q.kappa, c.q.length;
    points.push_back(p);
  }
  Eigen::VectorXd lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  auto scaled = [&](const Eigen::VectorXd& p) {
    Eigen::VectorXd out(p.size());
    for (Eigen::Index j = 0; j < p.size(); ++j) {
      const double w = hi[j] - lo[j];
      out[j] = w > 1e-12 ? (p[j] - lo[j]) / w : 0.0;
    }
    return out;
  };
  const std::vector<GraspConfiguration> spread = f.enumerate(k, seed, per_pick, extra);
  REQUIRE(spread.size() == std::min<size_t>(static_cast<size_t>(k), candidates.size()));
  REQUIRE(sameGrasp(spread.front(), candidates.front()));
  std::vector<Eigen::VectorXd> picked{scaled(points.front())};
  for (size_t s = 1; s < spread.size(); ++s) {
    // The farthest candidate from those picked so far, and spread[s] is that candidate.
    size_t best = 0;
    double best_d = -1.0;
    for (size_t i = 0; i < candidates.size(); ++i) {
      double d = std::numeric_limits<double>::infinity();
      for (const auto& p : picked) d = std::min(d, (scaled(points[i]) - p).squaredNorm());
      if (d > best_d) {
        best_d = d;
        best = i;
      }
    }
    REQUIRE(sameGrasp(spread[s], candidates[best]));
    picked.push_back(scaled(points[best]));
  }
}

}  // namespace

TEST_CASE("a family's spread is the farthest-point selection among its seeded samples") {
  // The circles a case-1 and a case-5 configuration wrap (tangent families over three
  // parameters, on-circle ones over two) and a tangent pair (families over one).
  const Arm arm = loadArm("octarm");
  GraspOptions o;
  o.wrap = 0.5;
  const Configuration q1{{-1.0, 3.5, -4.0}, {0.35, 0.35, 0.50}};
  const Configuration q5{{-1.0, 3.5, 3.5}, {0.35, 0.40, 0.50}};
  const auto t1 = planarTips(q1), t5 = planarTips(q5);
  const std::vector<GraspSet> sets{
      solveGrasps(arm, ObjectCircle{centreOf(t1[2], q1.kappa[2]), 0.25}, o),
      solveGrasps(arm, ObjectCircle{centreOf(t5[1], 3.5), 1.0 / 3.5}, o), pairProblem()};
  std::set<int> dimensions;
  for (const auto& set : sets) {
    for (const auto& report : set.cases) {
      for (const auto& f : report.families) {
        dimensions.insert(f->dimension());
        for (const int k : {1, 5, 40})
          requireSpreadAsDocumented(*f, k, 17u + static_cast<unsigned>(k));
      }
    }
  }
  CHECK(dimensions == std::set<int>{1, 2, 3});
}

TEST_CASE("a family draws its cell and parameters as std::uniform_real_distribution would") {
  // A 1-D family of one cell (cases 7-10 over s3): draw one picks the cell, draw two is s3.
  const GraspSet set = pairProblem();
  const auto& f = set.report(7).families.at(0);
  REQUIRE(f->cells().size() == 1);
  const ParameterCell& cell = f->cells().front();
  std::mt19937_64 rng(5), reference(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  GraspConfiguration g;
  for (int i = 0; i < 2000; ++i) {
    REQUIRE(f->sample(rng, &g));
    unit(reference);  // the cell's pick
    const double s3 = cell.lo[0] + unit(reference) * (cell.hi[0] - cell.lo[0]);
    REQUIRE(g.q.length[2] == s3);
  }
}
