// Collision checking throughput (docs/BENCHMARKS.md, "Collision checking"): the FCL capsule
// checker and the exact planar checker on random OctArm configurations among 5 obstacles
// (2 circles, 2 boxes, 1 polygon), certified motion checks next to OMPL's
// DiscreteMotionValidator at its default resolution, and certified checks of grasp-like
// motions that end touching the target.
#include <benchmark/benchmark.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <random>

#include "cgrasp/benchmarks/ReferenceCertification.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/validity/CertifiedMotionValidator.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
#include "cgrasp/validity/StateValidity.h"

using namespace cgrasp;
namespace ob = ompl::base;

namespace {

/// A fixed table scene over the OctArm's reach: the target polygon, a can, a cup, a crate,
/// a book.
Scene benchScene() {
  Scene s(loadArm("octarm"));
  s.source = "bench";
  s.objects.push_back(SceneObject::makeCircle("can", {-0.30, 0.55}, 0.05));
  s.objects.push_back(SceneObject::makeCircle("cup", {0.35, 0.95}, 0.04));
  s.objects.push_back(SceneObject::makeBox("crate", {0.05, 1.05}, {0.20, 0.10}, 0.3));
  s.objects.push_back(SceneObject::makeBox("book", {-0.45, 0.95}, {0.15, 0.22}, -0.6));
  s.objects.push_back(SceneObject::makePolygon(
      "box", {{0.40, 0.45}, {0.62, 0.48}, {0.52, 0.60}, {0.60, 0.72}, {0.42, 0.70}}));
  s.target = "box";
  return s;
}

/// benchScene with the target moved into the arm's reach (the arm curls towards -x), so
/// that motions can end touching it.
Scene graspScene() {
  Scene s = benchScene();
  for (SceneObject& o : s.objects) {
    if (o.id != s.target) continue;
    std::vector<Eigen::Vector2d> v = o.outline();
    for (Eigen::Vector2d& p : v) p += Eigen::Vector2d(-1.22, -0.20);
    o = SceneObject::makePolygon(o.id, v);
  }
  return s;
}

std::vector<Configuration> randomConfigurations(const Arm& arm, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Configuration> out;
  for (int k = 0; k < n; ++k) {
    Configuration q(arm.sectionCount());
    for (int i = 0; i < arm.sectionCount(); ++i) {
      q.kappa[i] = std::uniform_real_distribution<double>(arm.section(i).kappa.min,
                                                          arm.section(i).kappa.max)(rng);
      q.length[i] = std::uniform_real_distribution<double>(arm.section(i).length.min,
                                                           arm.section(i).length.max)(rng);
    }
    out.push_back(q);
  }
  return out;
}

template <class Checker>
void checkStates(benchmark::State& state, const Checker& checker) {
  const auto qs = randomConfigurations(checker.scene().arm, 4096, 1);
  size_t k = 0;
  int valid = 0;
  for (auto _ : state) {
    valid += checker.isValid(qs[k++ & 4095]) ? 1 : 0;
  }
  benchmark::DoNotOptimize(valid);
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}

void BM_FclChecker(benchmark::State& state) {
  const FclChecker checker(benchScene(), FclCheckerOptions{state.range(0) * 1e-4});
  checkStates(state, checker);
}
BENCHMARK(BM_FclChecker)->Arg(10)->Arg(50)->ArgName("excess_1e-4m");

void BM_ExactChecker(benchmark::State& state) {
  const ExactPlanarChecker checker(benchScene());
  checkStates(state, checker);
}
BENCHMARK(BM_ExactChecker);

void BM_ExactMargins(benchmark::State& state) {
  const ExactPlanarChecker checker(benchScene());
  const auto qs = randomConfigurations(checker.scene().arm, 4096, 2);
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.margins(qs[k++ & 4095]));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ExactMargins);

/// Motions from valid states towards random states, cut to `fraction` of the space's
/// maximum extent (OMPL's default planner range is 0.2).
struct MotionSet {
  ContinuumStateSpacePtr space;
  ob::SpaceInformationPtr si;
  std::vector<std::pair<Configuration, Configuration>> motions;
};

MotionSet motionSet(const CollisionCheckerPtr& checker, double fraction) {
  MotionSet m;
  m.space = std::make_shared<ContinuumStateSpace>(checker->scene().arm);
  m.si = std::make_shared<ob::SpaceInformation>(m.space);
  m.si->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(m.si, checker));
  m.si->setup();
  const auto qs = randomConfigurations(checker->scene().arm, 20000, 3);
  ob::ScopedState<> a(m.space), b(m.space), c(m.space);
  const double range = fraction * m.space->getMaximumExtent();
  for (size_t k = 0; k + 1 < qs.size() && m.motions.size() < 512; k += 2) {
    if (!checker->isValid(qs[k])) continue;
    m.space->setConfiguration(a.get(), qs[k]);
    m.space->setConfiguration(b.get(), qs[k + 1]);
    const double d = m.space->distance(a.get(), b.get());
    m.space->interpolate(a.get(), b.get(), std::min(1.0, range / d), c.get());
    m.motions.emplace_back(qs[k], m.space->configuration(c.get()));
  }
  return m;
}

/// Certifies the motions of `m` round robin; range(2) = 1 runs referenceCertify instead.
/// The sets hold hundreds of motions, far more than the validator's memory of its last
/// 16 verdicts, so every certification here is computed.
void certifyMotions(benchmark::State& state, const CollisionCheckerPtr& checker,
                    const MotionSet& m) {
  const CertifiedMotionValidator validator(m.si, checker);
  const bool reference = state.range(2) != 0;
  size_t k = 0;
  long checks = 0, valid = 0;
  for (auto _ : state) {
    const auto& mo = m.motions[k++ % m.motions.size()];
    const MotionCertificate c = reference ? referenceCertify(*checker, mo.first, mo.second)
                                          : validator.certify(mo.first, mo.second);
    checks += c.checks;
    valid += c.valid;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks_per_motion"] = static_cast<double>(checks) / state.iterations();
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}

void BM_CertifiedMotion(benchmark::State& state) {
  const CollisionCheckerPtr checker =
      state.range(1) == 0 ? CollisionCheckerPtr(std::make_shared<ExactPlanarChecker>(benchScene()))
                          : CollisionCheckerPtr(std::make_shared<FclChecker>(benchScene()));
  certifyMotions(state, checker, motionSet(checker, state.range(0) / 100.0));
}
// range(0): segment length in % of the maximum extent; range(1): 0 exact, 1 FCL margins;
// range(2): 1 for the reference (before) certification.
BENCHMARK(BM_CertifiedMotion)
    ->Args({20, 0, 0})
    ->Args({20, 0, 1})
    ->Args({5, 0, 0})
    ->Args({5, 0, 1})
    ->Args({1, 0, 0})
    ->Args({1, 0, 1})
    ->Args({20, 1, 0})
    ->Args({20, 1, 1})
    ->Args({5, 1, 0})
    ->ArgNames({"range_pct", "fcl", "reference"});

/// Grasp-like motions: each ends on a configuration that touches the target (target margin 0
/// to about 1e-12 m, every other margin positive), as a motion onto a grasp does by design.
/// The touching state is where a motion from a valid state towards a random one first meets
/// the target (and nothing else), found by bisection; the motion starts on that approach, at
/// most `fraction` of the space's maximum extent before the touch.
MotionSet graspApproachSet(const CollisionCheckerPtr& checker, double fraction) {
  MotionSet m;
  m.space = std::make_shared<ContinuumStateSpace>(checker->scene().arm);
  m.si = std::make_shared<ob::SpaceInformation>(m.space);
  m.si->setStateValidityChecker(std::make_shared<ContinuumValidityChecker>(m.si, checker));
  m.si->setup();
  const ExactPlanarChecker exact(checker->scene());
  const auto qs = randomConfigurations(checker->scene().arm, 40000, 4);
  ob::ScopedState<> a(m.space), b(m.space), c(m.space);
  const double range = fraction * m.space->getMaximumExtent();
  constexpr int kSamples = 400;
  for (size_t k = 0; k + 1 < qs.size() && m.motions.size() < 256; k += 2) {
    if (!exact.isValid(qs[k])) continue;
    int first = 1;
    while (first <= kSamples &&
           exact.isValid(interpolate(qs[k], qs[k + 1], static_cast<double>(first) / kSamples)))
      ++first;
    if (first > kSamples) continue;
    const Margins hit =
        exact.margins(interpolate(qs[k], qs[k + 1], static_cast<double>(first) / kSamples));
    if (!(hit.target < 0.0 && hit.objects > 0.0 && hit.self > 0.0)) continue;
    double lo = static_cast<double>(first - 1) / kSamples, hi = lo + 1.0 / kSamples;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Configuration q = interpolate(qs[k], qs[k + 1], mid);
      (exact.isValid(q) && exact.margins(q).target >= 0.0 ? lo : hi) = mid;
    }
    const Configuration touch = interpolate(qs[k], qs[k + 1], lo);
    const Margins at = exact.margins(touch);
    if (!(at.target >= 0.0 && at.target < 1e-9 && at.objects > 0.0 && at.self > 0.0)) continue;
    m.space->setConfiguration(a.get(), touch);
    m.space->setConfiguration(b.get(), qs[k]);
    const double d = m.space->distance(a.get(), b.get());
    m.space->interpolate(a.get(), b.get(), std::min(1.0, range / d), c.get());
    const Configuration start = m.space->configuration(c.get());
    if (!exact.isValid(start)) continue;
    m.motions.emplace_back(start, touch);
  }
  return m;
}

/// Certified checks of grasp-like motions (graspApproachSet).
void BM_CertifiedGraspApproach(benchmark::State& state) {
  const CollisionCheckerPtr checker =
      state.range(1) == 0 ? CollisionCheckerPtr(std::make_shared<ExactPlanarChecker>(graspScene()))
                          : CollisionCheckerPtr(std::make_shared<FclChecker>(graspScene()));
  const MotionSet m = graspApproachSet(checker, state.range(0) / 100.0);
  certifyMotions(state, checker, m);
  state.counters["motions"] = static_cast<double>(m.motions.size());
}
// range(0): longest approach in % of the maximum extent; range(1): 0 exact, 1 FCL margins;
// range(2): 1 for the reference (before) certification.
BENCHMARK(BM_CertifiedGraspApproach)
    ->Args({20, 0, 0})
    ->Args({20, 0, 1})
    ->Args({5, 0, 0})
    ->Args({5, 0, 1})
    ->Args({20, 1, 0})
    ->ArgNames({"range_pct", "fcl", "reference"});

void BM_DiscreteMotion(benchmark::State& state) {
  const CollisionCheckerPtr checker =
      state.range(1) == 0 ? CollisionCheckerPtr(std::make_shared<ExactPlanarChecker>(benchScene()))
                          : CollisionCheckerPtr(std::make_shared<FclChecker>(benchScene()));
  const MotionSet m = motionSet(checker, state.range(0) / 100.0);
  ob::DiscreteMotionValidator validator(m.si);
  std::vector<std::pair<ob::ScopedState<>, ob::ScopedState<>>> states;
  for (const auto& mo : m.motions) {
    ob::ScopedState<> a(m.space), b(m.space);
    m.space->setConfiguration(a.get(), mo.first);
    m.space->setConfiguration(b.get(), mo.second);
    states.emplace_back(a, b);
  }
  size_t k = 0;
  long checks = 0, valid = 0;
  for (auto _ : state) {
    const auto& st = states[k++ % states.size()];
    valid += validator.checkMotion(st.first.get(), st.second.get());
    checks += m.space->validSegmentCount(st.first.get(), st.second.get());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["max_checks_per_motion"] = static_cast<double>(checks) / state.iterations();
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}
BENCHMARK(BM_DiscreteMotion)
    ->Args({20, 0})
    ->Args({5, 0})
    ->Args({1, 0})
    ->Args({20, 1})
    ->ArgNames({"range_pct", "fcl"});

}  // namespace

BENCHMARK_MAIN();
