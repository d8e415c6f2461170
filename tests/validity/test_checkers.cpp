#include <catch2/catch.hpp>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <thread>

#include "RandomScenes.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
#include "cgrasp/validity/PlanarGeometry.h"

using namespace cgrasp;

namespace {

// CGRASP_VALIDITY_SAMPLES scales the random-configuration test (sanitizer runs may lower it);
// the default is the contract's 100,000.
int sampleCount() {
  if (const char* env = std::getenv("CGRASP_VALIDITY_SAMPLES")) return std::max(1, std::atoi(env));
  return 100000;
}

}  // namespace

TEST_CASE("the FCL checker never calls a colliding configuration free") {
  std::mt19937 rng(42);
  const int total = sampleCount();
  const int per_scene = 500;
  long colliding = 0, missed = 0, clear_above_excess = 0, false_positive_above = 0, near = 0,
       false_positive_near = 0, self_hits = 0;
  Evaluation ev;
  for (int done = 0; done < total;) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker exact(scene);
    const FclChecker fcl(scene);
    for (int k = 0; k < per_scene && done < total; ++k, ++done) {
      const Configuration q = test::randomConfiguration(scene.arm, rng);
      exact.evaluate(q, &ev);
      const bool fcl_free = !fcl.collides(q);
      const bool reference_collides = ev.clearance < -kContactTolerance;
      if (ev.self) ++self_hits;
      if (reference_collides) {
        ++colliding;
        if (fcl_free) {
          ++missed;
          FAIL_CHECK("missed contact in " << scene.source << " clearance " << ev.clearance);
        }
      } else if (ev.clearance > fcl.options().excess) {
        ++clear_above_excess;
        if (!fcl_free) ++false_positive_above;
      } else {
        ++near;
        if (!fcl_free) ++false_positive_near;
      }
      REQUIRE(exact.collides(q) == reference_collides);
    }
  }
  std::cout << "[validity] " << total << " random configurations: " << colliding
            << " colliding (exact; " << self_hits << " self), " << missed
            << " missed by FCL; false positives: " << false_positive_above << " / "
            << clear_above_excess << " with clearance > excess, " << false_positive_near << " / "
            << near << " with clearance in [0, excess]\n";
  REQUIRE(total >= 1);
  REQUIRE(missed == 0);
  // The capsules exceed the tubes by at most the excess: beyond it nothing may be flagged.
  REQUIRE(false_positive_above == 0);
  // Both outcomes must be frequent for the comparison to mean anything.
  REQUIRE(colliding > total / 10);
  REQUIRE(clear_above_excess > total / 10);
  if (total >= 100000) REQUIRE(self_hits > 0);
}

TEST_CASE("margins are lower bounds of the exact margins and agree with validity") {
  std::mt19937 rng(7);
  for (int s = 0; s < 40; ++s) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker exact(scene);
    const FclChecker fcl(scene);
    for (int k = 0; k < 50; ++k) {
      const Configuration q = test::randomConfiguration(scene.arm, rng);
      const Margins me = exact.margins(q), mf = fcl.margins(q);
      Evaluation ev;
      exact.evaluate(q, &ev);
      REQUIRE(me.min() == Approx(ev.clearance).margin(1e-12));
      REQUIRE((me.min() >= -kContactTolerance) == !exact.collides(q));
      REQUIRE(mf.objects <= me.objects + 1e-12);
      REQUIRE(mf.self <= me.self + 1e-12);
      REQUIRE(mf.target == Approx(me.target).margin(1e-12));
      // And not far below: the capsules' excess plus the GJK allowance.
      // (Beyond the excess no capsule touches, so the bound is a capsule distance.)
      if (me.objects > 1.1e-3 && me.objects < 1.0) REQUIRE(mf.objects >= me.objects - 1.2e-3);
    }
  }
}

TEST_CASE("a grasp touching the target exactly is accepted by both checkers") {
  std::mt19937 rng(9);
  int tested = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Scene scene(loadArm("octarm"));
    scene.squeeze = trial % 2 ? 0.0 : 0.012;
    const Configuration q = test::randomConfiguration(scene.arm, rng);
    scene.start = q;
    const auto tips = planarTips(q);
    const Arc arc = Arc::fromHeading(tips[2].point, tips[2].heading, q.kappa[2], q.length[2]);
    const double u = test::uniform(rng, 0.2, 0.8) * q.length[2];
    const Eigen::Vector2d p = arc.pointAt(u);
    const Eigen::Vector2d t = arc.tangentAt(u);
    // Towards the centre of curvature (either side for a straight section).
    Eigen::Vector2d inward(-t.y(), t.x());
    if (q.kappa[2] < 0.0) inward = -inward;
    const double allowance = scene.arm.section(2).radius - scene.squeeze;
    const Eigen::Vector2d v = p + allowance * inward;
    switch (trial % 3) {
      case 0:  // a polygon whose extreme vertex is at exactly the allowance
        scene.objects.push_back(SceneObject::makePolygon(
            "target", {v, v + 0.05 * inward + 0.02 * t, v + 0.05 * inward - 0.02 * t}));
        break;
      case 1:  // a circle
        scene.objects.push_back(SceneObject::makeCircle("target", v + 0.03 * inward, 0.03));
        break;
      default: {  // a box with a corner at v, diagonal along the inward normal
        const double half = 0.02;
        const double yaw = std::atan2(-inward.y(), inward.x()) + 0.7853981633974483;
        scene.objects.push_back(SceneObject::makeBox("target", v + std::sqrt(2.0) * half * inward,
                                                     {2 * half, 2 * half}, yaw));
      }
    }
    scene.target = "target";
    const ExactPlanarChecker exact(scene);
    const FclChecker fcl(scene);
    Evaluation ev;
    exact.evaluate(q, &ev);
    // Sections 1-2 may hit the object elsewhere; only the tip section's contact is built.
    const Arc a1 = Arc::fromHeading(tips[0].point, tips[0].heading, q.kappa[0], q.length[0]);
    const Arc a2 = Arc::fromHeading(tips[1].point, tips[1].heading, q.kappa[1], q.length[1]);
    if (exact.objectDistance(a1, 0) < 0.06 || exact.objectDistance(a2, 0) < 0.05 || ev.self) {
      continue;
    }
    ++tested;
    INFO("trial " << trial << " kappa3 " << q.kappa[2]);
    REQUIRE(std::abs(exact.margins(q).target) < 1e-9);
    REQUIRE(exact.isValid(q));
    REQUIRE(fcl.isValid(q));
    // Pressing 0.1 mm further is a collision for both.
    Scene deeper = scene;
    deeper.squeeze = scene.squeeze - 1e-4;
    if (deeper.squeeze >= 0.0) {
      REQUIRE_FALSE(ExactPlanarChecker(deeper).isValid(q));
      REQUIRE_FALSE(FclChecker(deeper).isValid(q));
    }
  }
  REQUIRE(tested > 100);
}

TEST_CASE("limits are part of validity and named in the hits") {
  Scene scene(loadArm("octarm"));
  scene.objects.push_back(SceneObject::makeCircle("far", {5.0, 5.0}, 0.1));
  scene.target = "far";
  const ExactPlanarChecker exact(scene);
  const FclChecker fcl(scene);
  Configuration q = scene.arm.midConfiguration();
  REQUIRE(exact.isValid(q));
  REQUIRE(fcl.isValid(q));
  q.kappa[1] = 0.0;  // outside section 2's printed range [3.27, 3.79]
  REQUIRE_FALSE(exact.isValid(q));
  REQUIRE_FALSE(fcl.isValid(q));
  Evaluation ev;
  exact.evaluate(q, &ev);
  REQUIRE(ev.hitNames(scene) == std::vector<std::string>{"limits"});
  fcl.evaluate(q, &ev);
  REQUIRE(ev.hitNames(scene) == std::vector<std::string>{"limits"});
}

TEST_CASE("self-collision between non-adjacent sections, with tube radii") {
  Scene scene(test::curlyArm());
  scene.objects.push_back(SceneObject::makeCircle("far", {5.0, 5.0}, 0.1));
  scene.target = "far";
  const ExactPlanarChecker exact(scene);
  const FclChecker fcl(scene);
  std::mt19937 rng(13);
  int self = 0, agree = 0;
  for (int k = 0; k < 20000; ++k) {
    const Configuration q = test::randomConfiguration(scene.arm, rng);
    Evaluation ev;
    exact.evaluate(q, &ev);
    if (ev.self) {
      ++self;
      REQUIRE(ev.hitNames(scene) == std::vector<std::string>{"self"});
      REQUIRE(fcl.collides(q));
      ++agree;
    }
  }
  REQUIRE(self > 0);
  REQUIRE(agree == self);
}

TEST_CASE("the same verdicts from two threads as from one") {
  std::mt19937 rng(21);
  const Scene scene = test::randomScene(rng);
  const ExactPlanarChecker exact(scene);
  const FclChecker fcl(scene);
  std::vector<Configuration> qs;
  for (int k = 0; k < 4000; ++k) qs.push_back(test::randomConfiguration(scene.arm, rng));
  auto verdicts = [&](const CollisionChecker& c) {
    std::vector<double> out;
    for (const auto& q : qs) {
      out.push_back(c.isValid(q) ? 1.0 : 0.0);
      out.push_back(c.margins(q).min());
    }
    return out;
  };
  for (const CollisionChecker* c :
       {static_cast<const CollisionChecker*>(&exact), static_cast<const CollisionChecker*>(&fcl)}) {
    const std::vector<double> single = verdicts(*c);
    std::vector<double> a, b;
    std::thread ta([&] { a = verdicts(*c); });
    std::thread tb([&] { b = verdicts(*c); });
    ta.join();
    tb.join();
    REQUIRE(a == single);
    REQUIRE(b == single);
  }
}

TEST_CASE("capped margins are the margins below the caps and at least the caps above them") {
  // min(true, cap) semantics: below its cap a component is the exact (uncapped) margin; at
  // or above it, any value >= the cap. Caps straddle the margins, down to negative ones
  // (sign questions) and 0, and up to infinity (no cap).
  std::mt19937 rng(44);
  long below = 0, above = 0, negative_caps = 0;
  for (int s = 0; s < 40; ++s) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker exact(scene);
    for (int k = 0; k < 500; ++k) {
      const Configuration q = test::randomConfiguration(scene.arm, rng);
      const Margins m = exact.margins(q);
      auto pick = [&](double value) {
        switch (rng() % 6) {
          case 0:
            return 0.0;
          case 1:
            return std::numeric_limits<double>::infinity();
          case 2:
            return value;  // exactly at the margin
          default:
            return value + test::uniform(rng, -0.3, 0.3);
        }
      };
      const Margins cap{pick(m.objects), pick(m.target), pick(m.self)};
      const Margins c = exact.cappedMargins(q, cap);
      const double truth[3] = {m.objects, m.target, m.self};
      const double caps[3] = {cap.objects, cap.target, cap.self};
      const double got[3] = {c.objects, c.target, c.self};
      for (int j = 0; j < 3; ++j) {
        INFO("scene " << s << " configuration " << k << " component " << j << ": true " << truth[j]
                      << ", cap " << caps[j] << ", capped " << got[j]);
        if (caps[j] < 0.0) ++negative_caps;
        if (truth[j] < caps[j]) {
          ++below;
          REQUIRE(std::abs(got[j] - truth[j]) <= 1e-12);
        } else {
          ++above;
          REQUIRE(got[j] >= caps[j]);
        }
      }
    }
  }
  REQUIRE(below > 10000);
  REQUIRE(above > 10000);
  REQUIRE(negative_caps > 1000);
}
