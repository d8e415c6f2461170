// Collision checking throughput (docs/BENCHMARKS.md, "Collision checking"): the FCL capsule
// checker and the exact planar checker on random OctArm configurations among 5 obstacles
// (2 circles, 2 boxes, 1 polygon), and certified motion checks next to OMPL's
// DiscreteMotionValidator at its default resolution.
#include <benchmark/benchmark.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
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

void BM_CertifiedMotion(benchmark::State& state) {
  const CollisionCheckerPtr checker =
      state.range(1) == 0 ? CollisionCheckerPtr(std::make_shared<ExactPlanarChecker>(benchScene()))
                          : CollisionCheckerPtr(std::make_shared<FclChecker>(benchScene()));
  const MotionSet m = motionSet(checker, state.range(0) / 100.0);
  const CertifiedMotionValidator validator(m.si, checker);
  size_t k = 0;
  long checks = 0, valid = 0;
  for (auto _ : state) {
    const auto& mo = m.motions[k++ % m.motions.size()];
    const MotionCertificate c = validator.certify(mo.first, mo.second);
    checks += c.checks;
    valid += c.valid;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks_per_motion"] = static_cast<double>(checks) / state.iterations();
  state.counters["valid_fraction"] = static_cast<double>(valid) / state.iterations();
}
// range(0): segment length in % of the maximum extent; range(1): 0 exact, 1 FCL margins.
BENCHMARK(BM_CertifiedMotion)
    ->Args({20, 0})
    ->Args({5, 0})
    ->Args({1, 0})
    ->Args({20, 1})
    ->Args({5, 1})
    ->ArgNames({"range_pct", "fcl"});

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
