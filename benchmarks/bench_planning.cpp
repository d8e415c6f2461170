// Planning time per solve, in process, without OMPL's benchmark harness: the harness runs
// every solve under a termination condition evaluated by a helper thread that sleeps in
// 1 ms slices and is joined when the solve returns, so any solve longer than that thread's
// first evaluation is recorded at about 1.2 ms or more (docs/BENCHMARKS.md). Here each
// solve gets a termination condition checked inline, and the planners are timed on the
// same 100 generated clutter scenes (`cgrasp generate --seed 1 --obstacles 1-4`), one
// solve per iteration cycling through the scenes, with the same checker and goal; and the
// paper's three operations, one scene each. Besides the mean (Google Benchmark's time),
// each reports the median and 95th percentile of its solves (`median_us`, `p95_us`).
#include <benchmark/benchmark.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/GraspProblem.h"
#include "cgrasp/planners/PlannerRegistry.h"
#include "cgrasp/planners/SceneGenerator.h"

using namespace cgrasp;

namespace {

struct Prepared {
  std::shared_ptr<GraspProblem> problem;
  ompl::base::PlannerPtr planner;
};

std::vector<Scene> clutterScenes() {
  SceneGeneratorOptions options;
  options.seed = 1;
  std::vector<Scene> scenes;
  for (const auto& g : generateScenes(loadArm("octarm"), 100, options)) scenes.push_back(g.scene);
  return scenes;
}

std::vector<Prepared> prepare(const std::string& planner, const std::vector<Scene>& scenes) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ompl::RNG::setSeed(7);
  std::vector<Prepared> out;
  for (const Scene& scene : scenes) {
    GraspProblemOptions po;
    po.count_checks = true;
    auto problem = std::make_shared<GraspProblem>(scene, po);
    if (!problem->feasible()) continue;
    auto ss = problem->simpleSetup();
    auto p = PlannerRegistry::instance().allocate(planner, ss->getSpaceInformation());
    ss->setPlanner(p);
    ss->setup();
    out.push_back({problem, p});
  }
  return out;
}

void solveEach(benchmark::State& state, const std::string& planner,
               const std::vector<Scene>& scenes) {
  const auto problems = prepare(planner, scenes);
  size_t i = 0, solved = 0, runs = 0;
  std::uint64_t checks = 0;
  std::vector<double> times;  // per solve, us: the targets are medians
  for (auto _ : state) {
    const Prepared& p = problems[i++ % problems.size()];
    p.problem->simpleSetup()->clear();
    const std::uint64_t before = p.problem->counter()->count();
    const auto start = std::chrono::steady_clock::now();
    const auto ptc = ompl::base::timedPlannerTerminationCondition(1.0);
    solved += p.planner->solve(ptc) == ompl::base::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
    times.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    checks += p.problem->counter()->count() - before;
    ++runs;
  }
  std::sort(times.begin(), times.end());
  state.counters["solved"] = static_cast<double>(solved) / static_cast<double>(runs);
  state.counters["checks"] = static_cast<double>(checks) / static_cast<double>(runs);
  state.counters["median_us"] = times[times.size() / 2];
  state.counters["p95_us"] = times[times.size() * 95 / 100];
}

}  // namespace

static void BM_Clutter_GraspConnect(benchmark::State& state) {
  solveEach(state, "GraspConnect", clutterScenes());
}
BENCHMARK(BM_Clutter_GraspConnect)->Unit(benchmark::kMicrosecond);
static void BM_Clutter_RRTConnect(benchmark::State& state) {
  solveEach(state, "RRTConnect", clutterScenes());
}
BENCHMARK(BM_Clutter_RRTConnect)->Unit(benchmark::kMicrosecond);
static void BM_Clutter_BiEST(benchmark::State& state) {
  solveEach(state, "BiEST", clutterScenes());
}
BENCHMARK(BM_Clutter_BiEST)->Unit(benchmark::kMicrosecond);
static void BM_Clutter_LBKPIECE1(benchmark::State& state) {
  solveEach(state, "LBKPIECE1", clutterScenes());
}
BENCHMARK(BM_Clutter_LBKPIECE1)->Unit(benchmark::kMicrosecond);

// The paper's three operations (data/scenes/op*.yaml), one scene per benchmark.
static void operation(benchmark::State& state, const std::string& planner) {
  static const char* const kNames[] = {"op1_grasp_lift", "op2_avoid_two", "op3_grasp_avoid"};
  const std::string path =
      std::string(CGRASP_SOURCE_DIR) + "/data/scenes/" + kNames[state.range(0)] + ".yaml";
  state.SetLabel(kNames[state.range(0)]);
  solveEach(state, planner, {loadScene(path)});
}
static void BM_Operation_GraspConnect(benchmark::State& state) {
  operation(state, "GraspConnect");
}
BENCHMARK(BM_Operation_GraspConnect)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);
static void BM_Operation_RRTConnect(benchmark::State& state) {
  operation(state, "RRTConnect");
}
BENCHMARK(BM_Operation_RRTConnect)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
