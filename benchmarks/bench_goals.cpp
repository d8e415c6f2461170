// Grasping configurations (issue 3 targets): all ten cases' finite solutions plus the
// set-up of the four families for one circle (or pair) under 10 us; one uniform sample
// from a family under 1 us; minimum enclosing circle plus all tangent pairs of a
// 100-vertex polygon under 50 us, growing linearly to 10,000 vertices.
#include <benchmark/benchmark.h>

#include <random>

#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/goals/TangentPairs.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

using namespace cgrasp;

namespace {
const Arm& arm() {
  static const Arm a = loadArm("octarm");
  return a;
}
// The circle a case-1 configuration wraps (cases 1 feasible, others not).
ObjectCircle caseOneCircle() {
  const Configuration q{{-1.0, 3.5, -4.0}, {0.35, 0.35, 0.50}};
  const auto tips = planarTips(q);
  return {tips[2].point + normalAt(tips[2].heading) / q.kappa[2], 0.25};
}
GraspOptions options() {
  GraspOptions o;
  o.wrap = 0.5;
  return o;
}
std::vector<Eigen::Vector2d> randomPolygon(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(0.3 + 0.1 * u(rng), 0.7 + 0.1 * u(rng));
  return p;
}
}  // namespace

// Cases 1-6: the four family set-ups (grid) and cases 5-6's finite solutions.
static void BM_SolveOneCircle(benchmark::State& state) {
  const ObjectCircle cir = caseOneCircle();
  const GraspOptions o = options();
  for (auto _ : state) benchmark::DoNotOptimize(solveGrasps(arm(), cir, o));
}
BENCHMARK(BM_SolveOneCircle)->Unit(benchmark::kMicrosecond);

// The same over a spread of problems, so one easy circle does not stand for all: circles
// wrapped by random OctArm configurations (section 3 on them, so some case is feasible),
// and circles placed at random over the workspace (most cases infeasible, which the set-up
// must prove). One solve per iteration, cycling through 256 circles.
std::vector<ObjectCircle> forwardCircles() {
  std::mt19937_64 rng(7);
  auto draw = [&rng](const Range& r) {
    return std::uniform_real_distribution<double>(r.min, r.max)(rng);
  };
  std::vector<ObjectCircle> out;
  while (out.size() < 256) {
    Configuration q({draw(arm().section(0).kappa), draw(arm().section(1).kappa), 0.0},
                    {draw(arm().section(0).length), draw(arm().section(1).length), 0.45});
    const double r = std::uniform_real_distribution<double>(0.13, 0.3)(rng);
    q.kappa[2] = (out.size() % 2 == 0 ? 1.0 : -1.0) / r;
    const auto tips = planarTips(q);
    out.push_back({tips[2].point + normalAt(tips[2].heading) / q.kappa[2], r});
  }
  return out;
}
std::vector<ObjectCircle> workspaceCircles() {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<ObjectCircle> out;
  for (int i = 0; i < 256; ++i)
    out.push_back({Eigen::Vector2d(-0.8 + 1.6 * u(rng), 0.1 + 0.9 * u(rng)), 0.1 + 0.25 * u(rng)});
  return out;
}
static void solveCycling(benchmark::State& state, const std::vector<ObjectCircle>& circles) {
  const GraspOptions o = options();
  size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(solveGrasps(arm(), circles[i++ % circles.size()], o));
}
static void BM_SolveOneCircleForward(benchmark::State& state) {
  solveCycling(state, forwardCircles());
}
BENCHMARK(BM_SolveOneCircleForward)->Unit(benchmark::kMicrosecond);
static void BM_SolveOneCircleWorkspace(benchmark::State& state) {
  solveCycling(state, workspaceCircles());
}
BENCHMARK(BM_SolveOneCircleWorkspace)->Unit(benchmark::kMicrosecond);

// Cases 7-10 for a tangent pair (finite solutions).
static void BM_SolveCirclePair(benchmark::State& state) {
  const Configuration q{{-1.0, 3.5, 6.0}, {0.35, 0.35, 0.45}};
  const auto tips = planarTips(q);
  const ObjectCircle a{tips[1].point + normalAt(tips[1].heading) / 3.5, 1.0 / 3.5};
  const ObjectCircle b{tips[2].point + normalAt(tips[2].heading) / 6.0, 1.0 / 6.0};
  const GraspOptions o = options();
  for (auto _ : state) benchmark::DoNotOptimize(solveGrasps(arm(), a, b, o));
}
BENCHMARK(BM_SolveCirclePair)->Unit(benchmark::kMicrosecond);

// One uniform sample from the case-1 family (rejection inside the active cells).
static void BM_FamilySample(benchmark::State& state) {
  const GraspSet set = solveGrasps(arm(), caseOneCircle(), options());
  const GraspFamilyPtr f = set.report(1).families.at(0);
  std::mt19937_64 rng(1);
  GraspConfiguration g;
  for (auto _ : state) benchmark::DoNotOptimize(f->sample(rng, &g));
}
BENCHMARK(BM_FamilySample);

static void BM_EnclosingCircleAndPairs(benchmark::State& state) {
  const auto polygon = randomPolygon(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const ObjectCircle mec = minimumEnclosingCircle(polygon);
    benchmark::DoNotOptimize(tangentPairs(polygon, mec));
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_EnclosingCircleAndPairs)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

BENCHMARK_MAIN();
