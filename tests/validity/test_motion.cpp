#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <catch2/catch.hpp>
#include <optional>
#include <random>
#include <thread>

#include "RandomScenes.h"
#include "cgrasp/benchmarks/ReferenceCertification.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/validity/CertifiedMotionValidator.h"
#include "cgrasp/validity/CountingChecker.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
#include "cgrasp/validity/StateValidity.h"

using namespace cgrasp;
namespace ob = ompl::base;

namespace {

struct Setup {
  ContinuumStateSpacePtr space;
  ob::SpaceInformationPtr si;
  CollisionCheckerPtr checker;
  std::shared_ptr<CertifiedMotionValidator> certified;

  explicit Setup(CollisionCheckerPtr c) : checker(std::move(c)) {
    space = std::make_shared<ContinuumStateSpace>(checker->scene().arm);
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(si, checker));
    certified = std::make_shared<CertifiedMotionValidator>(si, checker);
    si->setMotionValidator(certified);
    si->setup();
  }
  ob::ScopedState<> state(const Configuration& q) const {
    ob::ScopedState<> s(space);
    space->setConfiguration(s.get(), q);
    return s;
  }
};

Configuration nearby(const Arm& arm, const Configuration& a, double scale, std::mt19937& rng) {
  Configuration b = a;
  for (int i = 0; i < arm.sectionCount(); ++i) {
    const SectionSpec& s = arm.section(i);
    b.kappa[i] = std::clamp(a.kappa[i] + scale * test::uniform(rng, -1, 1) * s.kappa.width(),
                            s.kappa.min, s.kappa.max);
    b.length[i] = std::clamp(a.length[i] + scale * test::uniform(rng, -1, 1) * s.length.width(),
                             s.length.min, s.length.max);
  }
  return b;
}

/// Worst margins along the motion, sampled densely with the exact checker.
Margins sampledWorst(const ExactPlanarChecker& exact, const Configuration& a,
                     const Configuration& b, int samples) {
  Margins worst{1e300, 1e300, 1e300};
  for (int k = 0; k <= samples; ++k) {
    const Margins m = exact.margins(interpolate(a, b, static_cast<double>(k) / samples));
    worst.objects = std::min(worst.objects, m.objects);
    worst.target = std::min(worst.target, m.target);
    worst.self = std::min(worst.self, m.self);
  }
  return worst;
}

/// The OctArm's ranges with slender 5 mm tubes.
Arm slenderOctArm() {
  std::vector<SectionSpec> sections = loadArm("octarm").sections();
  for (auto& s : sections) s.radius = 0.005;
  return Arm("slender", sections);
}

/// A scene with one tiny obstacle and a far target.
Scene thinObstacleScene(const Eigen::Vector2d& where, double radius,
                        const Arm& arm = loadArm("octarm")) {
  Scene scene(arm);
  scene.objects.push_back(SceneObject::makeCircle("pin", where, radius));
  scene.objects.push_back(SceneObject::makeCircle("target", {3.0, 3.0}, 0.05));
  scene.target = "target";
  scene.source = "thin obstacle";
  return scene;
}

}  // namespace

TEST_CASE("the fast certification agrees with the reference one, and its motions are clear") {
  // Random scenes and motions of every length, the approach to touching states included
  // (motions that end where a motion first meets the target). Verdicts must be the same;
  // last_valid may be earlier (a look-ahead state proved the motion invalid) but its state
  // is strictly valid; valid motions are densely collision-free; and the faster one never
  // evaluates more configurations in total.
  std::mt19937 rng(36);
  long fast_checks = 0, reference_checks = 0, counted = 0;
  int valid = 0, invalid = 0, touching = 0;
  for (int s = 0; s < 40; ++s) {
    const Scene scene = test::randomScene(rng);
    auto exact = std::make_shared<ExactPlanarChecker>(scene);
    auto counting = std::make_shared<CountingChecker>(exact);
    const Setup setup(counting);
    const CertifiedMotionOptions& o = setup.certified->options();
    for (int k = 0; k < 40; ++k) {
      const Configuration a = test::randomConfiguration(scene.arm, rng);
      if (!exact->isValid(a)) continue;
      // Odd motions: short to long; even ones: long, cut where they first meet the target.
      Configuration b = nearby(scene.arm, a, k % 2 == 0 ? 0.6 : k % 3 == 0 ? 0.2 : 0.03, rng);
      if (k % 2 == 0) {
        // Cut the motion where it first meets the target, when it does: a touching end.
        double lo = 0.0, hi = -1.0;
        for (int j = 1; j <= 200 && hi < 0.0; ++j) {
          const Margins m = exact->margins(interpolate(a, b, j / 200.0));
          if (m.objects < 0.0 || m.self < 0.0) break;
          if (m.target < 0.0)
            hi = j / 200.0;
          else
            lo = j / 200.0;
        }
        if (hi > 0.0) {
          for (int it = 0; it < 60; ++it) {
            const double mid = 0.5 * (lo + hi);
            (exact->margins(interpolate(a, b, mid)).target >= 0.0 ? lo : hi) = mid;
          }
          b = interpolate(a, b, lo);
          ++touching;
        }
      }
      const MotionCertificate ref = referenceCertify(*exact, a, b, o);
      counting->reset();
      const MotionCertificate cert = setup.certified->certify(a, b);
      INFO("scene " << s << " motion " << k << ": reference " << ref.valid << " after "
                    << ref.checks << " checks, fast " << cert.valid << " after " << cert.checks);
      REQUIRE(cert.valid == ref.valid);
      REQUIRE(static_cast<long>(counting->count()) <= cert.checks);
      counted += static_cast<long>(counting->count());
      fast_checks += cert.checks;
      reference_checks += ref.checks;
      if (!cert.valid) {
        ++invalid;
        REQUIRE(cert.last_valid <= ref.last_valid);
        REQUIRE(exact->isValid(interpolate(a, b, cert.last_valid)));
        continue;
      }
      ++valid;
      REQUIRE(cert.last_valid == 1.0);
      const Margins worst = sampledWorst(*exact, a, b, 400);
      REQUIRE(worst.objects >= -kContactTolerance);
      REQUIRE(worst.self >= -kContactTolerance);
      REQUIRE(worst.target >= -o.target_forgiveness - kContactTolerance);
    }
  }
  INFO("checks: fast " << fast_checks << ", reference " << reference_checks);
  REQUIRE(valid > 200);
  REQUIRE(invalid > 100);
  REQUIRE(touching > 30);
  REQUIRE(counted > 0);
  REQUIRE(fast_checks <= reference_checks);
}

TEST_CASE("certified motions are collision-free under dense sampling") {
  std::mt19937 rng(31);
  int certified = 0, rejected = 0;
  for (int s = 0; s < 30; ++s) {
    const Scene scene = test::randomScene(rng);
    auto exact = std::make_shared<ExactPlanarChecker>(scene);
    const Setup setup(exact);
    for (int k = 0; k < 40; ++k) {
      const Configuration a = test::randomConfiguration(scene.arm, rng);
      if (!exact->isValid(a)) continue;
      const Configuration b = nearby(scene.arm, a, k % 2 ? 0.3 : 0.05, rng);
      const MotionCertificate cert = setup.certified->certify(a, b);
      REQUIRE(cert.checks >= 1);
      if (!cert.valid) {
        ++rejected;
        continue;
      }
      ++certified;
      const Margins worst = sampledWorst(*exact, a, b, 600);
      INFO("scene " << s << " motion " << k);
      REQUIRE(worst.objects >= -kContactTolerance);
      REQUIRE(worst.self >= -kContactTolerance);
      REQUIRE(worst.target >= -setup.certified->options().target_forgiveness - kContactTolerance);
    }
  }
  REQUIRE(certified > 100);
  REQUIRE(rejected > 20);
}

TEST_CASE("motions certified with the FCL checker's margins are collision-free too") {
  std::mt19937 rng(32);
  int certified = 0;
  for (int s = 0; s < 10; ++s) {
    const Scene scene = test::randomScene(rng);
    const ExactPlanarChecker exact(scene);
    const Setup setup(std::make_shared<FclChecker>(scene));
    for (int k = 0; k < 15; ++k) {
      const Configuration a = test::randomConfiguration(scene.arm, rng);
      if (!exact.isValid(a)) continue;
      const Configuration b = nearby(scene.arm, a, 0.2, rng);
      if (!setup.certified->certify(a, b).valid) continue;
      ++certified;
      const Margins worst = sampledWorst(exact, a, b, 400);
      REQUIRE(worst.objects >= -kContactTolerance);
      REQUIRE(worst.self >= -kContactTolerance);
      REQUIRE(worst.target >= -1e-3 - kContactTolerance);
    }
  }
  REQUIRE(certified > 10);
}

TEST_CASE("a thin obstacle crossed by a fast sweep: DiscreteMotionValidator misses, ours catches") {
  // OMPL's discrete validator samples every 1% of the space's extent (2.8 cm of the scaled
  // metric for the OctArm's ranges). Where the tip travels further than its tube's diameter
  // between two samples, a 1 mm pin on its path between them is never seen. The OctArm's
  // 50 mm tip tube rarely allows that (no gap in 3000 random sweeps); a slender arm with
  // the same ranges and 5 mm tubes does. Search random sweeps for such a gap.
  const Arm arm = slenderOctArm();
  const Setup probe(std::make_shared<ExactPlanarChecker>(thinObstacleScene({3, 0}, 0.001, arm)));
  std::mt19937 rng(35);
  bool found = false;
  for (int trial = 0; trial < 3000 && !found; ++trial) {
    const Configuration a = test::randomConfiguration(arm, rng);
    const Configuration b = test::randomConfiguration(arm, rng);
    const auto sa = probe.state(a), sb = probe.state(b);
    const unsigned steps = probe.space->validSegmentCount(sa.get(), sb.get());
    for (unsigned j = 0; j < steps && !found; ++j) {
      const double t = (j + 0.5) / steps;
      const Eigen::Vector2d pin = planarTips(interpolate(a, b, t)).back().point;
      const Scene scene = thinObstacleScene(pin, 0.001, arm);
      auto exact = std::make_shared<ExactPlanarChecker>(scene);
      bool samples_clear = true;
      for (unsigned k = 0; k <= steps && samples_clear; ++k) {
        samples_clear = exact->isValid(interpolate(a, b, static_cast<double>(k) / steps));
      }
      if (!samples_clear) continue;
      found = true;
      INFO("trial " << trial << ", discrete validator steps: " << steps);
      REQUIRE_FALSE(exact->isValid(interpolate(a, b, t)));  // the sweep does hit the pin
      const Setup setup(exact);
      ob::DiscreteMotionValidator discrete(setup.si);
      const auto s1 = setup.state(a), s2 = setup.state(b);
      REQUIRE(setup.space->validSegmentCount(s1.get(), s2.get()) == steps);
      CHECK(discrete.checkMotion(s1.get(), s2.get()));                // missed
      CHECK_FALSE(setup.certified->checkMotion(s1.get(), s2.get()));  // caught
      // The FCL-based certificate catches it as well.
      const Setup with_fcl(std::make_shared<FclChecker>(scene));
      CHECK_FALSE(with_fcl.certified->checkMotion(s1.get(), s2.get()));
      // OMPL's three-argument semantics: a valid state before the contact.
      std::pair<ob::State*, double> last(setup.si->allocState(), -1.0);
      REQUIRE_FALSE(setup.certified->checkMotion(s1.get(), s2.get(), last));
      REQUIRE(last.second >= 0.0);
      REQUIRE(last.second < t);
      REQUIRE(setup.si->isValid(last.first));
      setup.si->freeState(last.first);
      std::pair<ob::State*, double> no_state(nullptr, -1.0);
      REQUIRE_FALSE(setup.certified->checkMotion(s1.get(), s2.get(), no_state));
      REQUIRE(no_state.second >= 0.0);
      REQUIRE(no_state.second <= 1.0);
      REQUIRE(setup.certified->getInvalidMotionCount() == 3);
      REQUIRE(setup.certified->getValidMotionCount() == 0);
    }
  }
  REQUIRE(found);
}

TEST_CASE("thin obstacles anywhere on fast sweeps are caught") {
  std::mt19937 rng(33);
  int caught = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Arm arm = loadArm("octarm");
    const Configuration a = test::randomConfiguration(arm, rng);
    Configuration b = test::randomConfiguration(arm, rng);
    const double t = test::uniform(rng, 0.05, 0.95);
    const int section = static_cast<int>(rng() % 3);
    const Configuration mid = interpolate(a, b, t);
    const Eigen::Vector2d pin =
        planarPointOnSection(mid, section, test::uniform(rng, 0.0, 1.0) * mid.length[section])
            .point;
    const Scene scene = thinObstacleScene(pin, 0.0005);
    auto exact = std::make_shared<ExactPlanarChecker>(scene);
    if (!exact->isValid(a) || !exact->isValid(b) || exact->margins(a).self < 0) continue;
    const Setup setup(exact);
    REQUIRE_FALSE(setup.certified->certify(a, b).valid);
    ++caught;
  }
  REQUIRE(caught > 100);  // the rest put the pin where a or b touches it
}

TEST_CASE("the approach to a grasp that touches the target terminates and is valid") {
  // End configuration touching a target polygon exactly with its tip section.
  const Configuration goal({0.5, 3.5, 6.0}, {0.35, 0.30, 0.45});
  const auto tips = planarTips(goal);
  const Arc arc = Arc::fromHeading(tips[2].point, tips[2].heading, goal.kappa[2], goal.length[2]);
  const double u = 0.5 * goal.length[2];
  const Eigen::Vector2d p = arc.pointAt(u), t = arc.tangentAt(u);
  const Eigen::Vector2d inward(-t.y(), t.x());  // kappa > 0: the centre side
  Scene scene(loadArm("octarm"));
  const Eigen::Vector2d v = p + scene.arm.section(2).radius * inward;
  scene.objects.push_back(SceneObject::makePolygon(
      "box", {v, v + 0.04 * inward + 0.02 * t, v + 0.04 * inward - 0.02 * t}));
  scene.target = "box";
  for (const CollisionCheckerPtr& checker :
       {CollisionCheckerPtr(std::make_shared<ExactPlanarChecker>(scene)),
        CollisionCheckerPtr(std::make_shared<FclChecker>(scene))}) {
    REQUIRE(checker->isValid(goal));
    REQUIRE(std::abs(checker->margins(goal).target) < 1e-9);
    const Setup setup(checker);
    const Configuration start({0.5, 3.5, 2.0}, {0.35, 0.30, 0.45});
    REQUIRE(checker->isValid(start));
    const MotionCertificate cert = setup.certified->certify(start, goal);
    INFO(checker->name() << ": " << cert.checks << " checks");
    REQUIRE(cert.valid);
    REQUIRE(cert.checks < 2000);
  }
}

namespace {

/// A grasp-like wrap: b's distal section touches a target that lies inside b's distal circle
/// (the vertex nearest the arc's middle on the tube's inner surface); a is b with the
/// distal section relaxed. With `poke` > 0, one vertex lies that far outside the shrunk
/// circle instead, a little beyond b's distal tip, and a is b slightly less curled and
/// longer, so that the sweep presses into that vertex by about `poke` while b clears it.
struct WrapCase {
  Scene scene;
  Configuration a, b;
};

std::optional<WrapCase> makeWrapCase(std::mt19937& rng, double poke) {
  const Arm arm = rng() % 3 == 0 ? test::curlyArm() : loadArm("octarm");
  const SectionSpec& d = arm.section(2);
  const double need = d.radius, beyond = 2.0 * need + 0.01;
  Configuration b = test::randomConfiguration(arm, rng);
  if (poke > 0.0) b.length[2] = test::uniform(rng, d.length.min, d.length.max - beyond - 0.1);
  const PlanarPose base = planarTips(b)[2];
  const SectionCircle circle = sectionCircle(base, b.kappa[2]);
  const double reach = circle.radius() - need;
  if (!(reach > 0.03) || !(reach < 1.0) || b.length[2] + beyond > 0.9 * M_PI * circle.radius()) {
    return std::nullopt;
  }
  const Arc on_circle = Arc::fromHeading(base.point, base.heading, b.kappa[2], 10.0);
  const Eigen::Vector2d at =
      on_circle.pointAt(poke > 0.0 ? b.length[2] + beyond : 0.5 * b.length[2]);
  const Eigen::Vector2d toward = (circle.center - at).normalized();
  std::vector<Eigen::Vector2d> outline =
      test::randomStar(rng, circle.center, 7, 0.3 * reach, 0.9 * reach);
  size_t nearest = 0;
  for (size_t k = 1; k < outline.size(); ++k) {
    if ((outline[k] - at).norm() < (outline[nearest] - at).norm()) nearest = k;
  }
  outline[nearest] = at + (need - poke) * toward;
  Scene scene(arm);
  scene.objects.push_back(SceneObject::makePolygon("target", outline));
  scene.target = "target";
  scene.source = "wrap";
  Configuration a = b;
  if (poke > 0.0) {
    // a's arc passes the vertex about 1.3-2 pokes further out (the gap of a less curled
    // arc grows as (K - k) u^2 / 2), the sweep's gap shrinks towards b's, and the arc is
    // long enough to reach the vertex for most of the way.
    const double u = b.length[2] + beyond;
    a.kappa[2] =
        b.kappa[2] - std::copysign(2.0 * test::uniform(rng, 1.3, 2.0) * poke / (u * u), b.kappa[2]);
    a.length[2] = u + 0.1;
  } else {
    a.kappa[2] = std::clamp(b.kappa[2] * test::uniform(rng, -0.5, 0.95), d.kappa.min, d.kappa.max);
    a.length[2] = test::uniform(rng, d.length.min, d.length.max);
  }
  return WrapCase{scene, a, b};
}

}  // namespace

TEST_CASE("a wrapping motion onto the target is certified in a few checks and stays clear") {
  std::mt19937 rng(41);
  int wraps = 0, pokes = 0;
  long ours = 0, stepped = 0;  // checks: ours, and stepping towards the contact
  for (int trial = 0; trial < 400; ++trial) {
    const bool poke = trial % 2 == 1;
    const std::optional<WrapCase> made = makeWrapCase(rng, poke ? 0.01 : 0.0);
    if (!made) continue;
    const WrapCase& w = *made;
    auto exact = std::make_shared<ExactPlanarChecker>(w.scene);
    if (!exact->isValid(w.a)) continue;
    const Setup setup(exact);
    const double f = setup.certified->options().target_forgiveness;
    const MotionCertificate cert = setup.certified->certify(w.a, w.b);
    const Margins worst = sampledWorst(*exact, w.a, w.b, 2000);
    INFO("trial " << trial << ": " << cert.checks << " checks, worst target " << worst.target);
    if (cert.valid) {
      // Soundness, against dense sampling with the exact checker.
      REQUIRE(worst.self >= -kContactTolerance);
      REQUIRE(worst.target >= -f - kContactTolerance);
    }
    if (poke) {
      // 1 cm out of the circle: the closed form must not apply; where the sweep presses
      // the vertex deeper than the forgiveness, no certificate may pass it.
      if (exact->isValid(w.b) && worst.target < -f) {
        REQUIRE_FALSE(cert.valid);
        ++pokes;
      }
      continue;
    }
    if (!exact->isValid(w.b) || worst.self < 0.0) continue;
    // Inside the circle, the sweep never enters it: at most the rounding slack.
    REQUIRE(worst.target >= -0.5 * f - kContactTolerance);
    // The target drops out: the certification is the one of the same motion with the
    // target far away, query for query.
    REQUIRE(cert.valid);
    Scene bare = w.scene;
    bare.objects = {SceneObject::makeCircle("target", {5.0, 5.0}, 0.01)};
    const Setup without(std::make_shared<ExactPlanarChecker>(bare));
    REQUIRE(cert.checks == without.certified->certify(w.a, w.b).checks);
    ours += cert.checks;
    stepped += referenceCertify(*exact, w.a, w.b, setup.certified->options()).checks;
    ++wraps;
  }
  REQUIRE(wraps > 60);
  REQUIRE(pokes > 20);
  INFO(ours << " checks, against " << stepped << " stepping towards the contact");
  REQUIRE(3 * ours < stepped);
}

TEST_CASE("motion verdicts from two threads equal those from one") {
  std::mt19937 rng(34);
  const Scene scene = test::randomScene(rng);
  auto exact = std::make_shared<ExactPlanarChecker>(scene);
  const Setup setup(exact);
  std::vector<std::pair<Configuration, Configuration>> motions;
  while (motions.size() < 300) {
    const Configuration a = test::randomConfiguration(scene.arm, rng);
    if (exact->isValid(a)) motions.emplace_back(a, nearby(scene.arm, a, 0.2, rng));
  }
  // Verdicts, not check counts: a motion the other thread has just certified is
  // answered from the validator's memory of recent motions, with no checks.
  auto run = [&] {
    std::vector<std::pair<bool, double>> out;
    for (const auto& m : motions) {
      const MotionCertificate c = setup.certified->certify(m.first, m.second);
      out.emplace_back(c.valid, c.last_valid);
    }
    return out;
  };
  const std::vector<std::pair<bool, double>> single = run();
  std::vector<std::pair<bool, double>> x, y;
  std::thread tx([&] { x = run(); });
  std::thread ty([&] { y = run(); });
  tx.join();
  ty.join();
  REQUIRE(x == single);
  REQUIRE(y == single);
}

TEST_CASE("a motion certified once is answered again from memory, with the same verdict") {
  std::mt19937 rng(35);
  const Scene scene = test::randomScene(rng);
  auto exact = std::make_shared<ExactPlanarChecker>(scene);
  const Setup setup(exact);
  const Setup fresh(exact);  // a second validator: the reference, asked each motion once
  int valid = 0, invalid = 0;
  for (int k = 0; k < 200; ++k) {
    const Configuration a = test::randomConfiguration(scene.arm, rng);
    if (!exact->isValid(a)) continue;
    const Configuration b = nearby(scene.arm, a, 0.3, rng);
    const MotionCertificate first = setup.certified->certify(a, b);
    const MotionCertificate again = setup.certified->certify(a, b);
    const MotionCertificate reference = fresh.certified->certify(a, b);
    REQUIRE(first.checks > 0);
    // Valid motions are remembered; an invalid one is judged afresh.
    CHECK((again.checks == 0) == reference.valid);
    CHECK(again.valid == reference.valid);
    CHECK(again.last_valid == reference.last_valid);
    // The state overloads answer alike from the same memory.
    const auto sa = setup.state(a), sb = setup.state(b);
    const bool by_states = setup.si->checkMotion(sa.get(), sb.get());
    CHECK(by_states == reference.valid);
    // A motion that differs in one coordinate by a picometre is judged afresh, and so is
    // the reverse motion. (One ulp would not do: the state overload's motion above is
    // between the configurations the state space rounds a and b to, which may be b's
    // neighbour, and that motion was judged.)
    Configuration c = b;
    c.kappa[2] += 1e-12;
    CHECK(setup.certified->certify(a, c).checks > 0);
    Configuration from = a;
    from.length[0] += 1e-12;
    CHECK(setup.certified->certify(from, b).checks > 0);
    if (exact->isValid(b)) CHECK(setup.certified->certify(b, a).checks > 0);
    (reference.valid ? valid : invalid) += 1;
  }
  CHECK(valid > 20);
  CHECK(invalid > 20);
}

TEST_CASE("certify and both checkMotion overloads judge alike, in any order, on any budget") {
  // The validator's memory serves all three, so they must give one verdict for a motion:
  // the same budget of checks in each, whichever asked first.
  std::mt19937 rng(36);
  const Scene scene = test::randomScene(rng);
  auto exact = std::make_shared<ExactPlanarChecker>(scene);
  const Setup setup(exact);
  int valid = 0, invalid = 0;
  for (int budget : {1, 2, 3, 5, 8, 100000}) {
    CertifiedMotionOptions options;
    options.max_checks = budget;
    auto make = [&] {
      return std::make_shared<CertifiedMotionValidator>(setup.si, exact, options);
    };
    const auto reference_states = make(), reference_configurations = make();
    const auto states_first = make(), configurations_first = make();
    for (int k = 0; k < 60; ++k) {
      const Configuration a0 = test::randomConfiguration(scene.arm, rng);
      if (!exact->isValid(a0)) continue;
      const auto sa = setup.state(a0), sb = setup.state(nearby(scene.arm, a0, 0.2, rng));
      // The configurations the state overloads see.
      const Configuration a = setup.space->configuration(sa.get());
      const Configuration b = setup.space->configuration(sb.get());
      const bool by_states = reference_states->checkMotion(sa.get(), sb.get());
      const MotionCertificate by_configurations = reference_configurations->certify(a, b);
      INFO("budget " << budget << ", motion " << k);
      CHECK(by_states == by_configurations.valid);
      CHECK(states_first->checkMotion(sa.get(), sb.get()) == by_states);
      CHECK(states_first->certify(a, b).valid == by_configurations.valid);
      std::pair<ob::State*, double> last(nullptr, 0.0);
      CHECK(states_first->checkMotion(sa.get(), sb.get(), last) == by_configurations.valid);
      CHECK(configurations_first->certify(a, b).valid == by_configurations.valid);
      CHECK(configurations_first->checkMotion(sa.get(), sb.get()) == by_states);
      (by_states ? valid : invalid) += 1;
    }
  }
  CHECK(valid > 20);
  CHECK(invalid > 20);
}
