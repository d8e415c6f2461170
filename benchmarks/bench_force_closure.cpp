// Force closure and quality of one grasping configuration (goals/ForceClosure.h), target
// < 100 us per OctArm configuration: contacts, wrenches, Qhull's hull and the verdict.
// Grasps of a cylinder (wrap 1.2, spread over every feasible family) and the goal
// configurations of two polygon scenes (wrap 0.5, vertex contacts); and the enclosure bound
// alone on those.
#include <benchmark/benchmark.h>

#include "cgrasp/goals/EnclosureBound.h"
#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/GraspProblem.h"

using namespace cgrasp;

namespace {
const Arm& arm() {
  static const Arm a = loadArm("octarm");
  return a;
}

std::vector<GraspConfiguration> spread(const GraspSet& set) {
  std::vector<GraspConfiguration> out;
  for (const auto& report : set.cases)
    for (const auto& family : report.families)
      for (const auto& g : family->enumerate(16)) out.push_back(g);
  return out;
}

void run(benchmark::State& state, const SceneObject& object, const GraspSet& set) {
  const std::vector<GraspConfiguration> grasps = spread(set);
  if (grasps.empty()) {
    state.SkipWithError("no grasp");
    return;
  }
  size_t i = 0, closure = 0, calls = 0;
  for (auto _ : state) {
    const GraspQuality q = evaluateGrasp(arm(), grasps[i++ % grasps.size()].q, object, 0.0);
    closure += q.force_closure ? 1 : 0;
    ++calls;
    benchmark::DoNotOptimize(q.quality);
  }
  state.counters["configurations"] = static_cast<double>(grasps.size());
  state.counters["force_closure_share"] = static_cast<double>(closure) / static_cast<double>(calls);
}
}  // namespace

static void BM_EvaluateGraspCylinder(benchmark::State& state) {
  const SceneObject can = SceneObject::makeCircle("can", {-0.2, 0.5}, 0.11);
  GraspOptions o;
  o.wrap = 1.2;
  run(state, can,
      solveGrasps(arm(), ObjectCircle{can.center, can.radius + arm().section(2).radius}, o));
}
BENCHMARK(BM_EvaluateGraspCylinder)->Unit(benchmark::kMicrosecond);

// The goal configurations of a scene's planning problem: what GraspProblem rates.
static void BM_EvaluateGraspScene(benchmark::State& state, const char* file, bool as_goal) {
  const GraspProblem problem(loadScene(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/" + file));
  if (!problem.goal()) {
    state.SkipWithError("no goal");
    return;
  }
  const SceneObject& target = problem.scene().targetObject();
  const auto& entries = problem.goal()->entries();
  ForceClosureOptions options;
  options.epsilon_only_if_needed = as_goal;  // as GraspProblem rates its goal
  size_t i = 0;
  for (auto _ : state) {
    const GraspQuality q = evaluateGrasp(problem.scene().arm, entries[i++ % entries.size()].grasp.q,
                                         target, problem.scene().squeeze, options);
    benchmark::DoNotOptimize(q.quality);
  }
  state.counters["configurations"] = static_cast<double>(entries.size());
}
BENCHMARK_CAPTURE(BM_EvaluateGraspScene, op1_hexagon, "op1_grasp_lift.yaml", false)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EvaluateGraspScene, op1_hexagon_as_goal, "op1_grasp_lift.yaml", true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EvaluateGraspScene, demo_as_goal, "demo.yaml", true)
    ->Unit(benchmark::kMicrosecond);

// The enclosure bound alone (goals/EnclosureBound.h), what the goal's ratings run first on
// every free grasp to skip the contact analysis: on grasps spread over every family that
// wraps a scene target's enclosing circle (grown by the tube) at the scene's wrap.
static void BM_EnclosureBoundScene(benchmark::State& state, const char* file) {
  const Scene scene = loadScene(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/" + file);
  const SceneObject& target = scene.targetObject();
  const ObjectFrame frame = objectFrame(target);
  GraspOptions o;
  o.wrap = scene.wrap;
  const std::vector<GraspConfiguration> grasps = spread(solveGrasps(
      scene.arm, ObjectCircle{frame.reference, frame.radius + scene.arm.section(2).radius}, o));
  if (grasps.empty()) {
    state.SkipWithError("no grasp");
    return;
  }
  const EnclosureBound bound(target, frame);
  size_t i = 0, ruled_out = 0, calls = 0;
  for (auto _ : state) {
    const bool ruled = bound.ruledOut(scene.arm, grasps[i++ % grasps.size()].q);
    ruled_out += ruled ? 1 : 0;
    ++calls;
    benchmark::DoNotOptimize(ruled);
  }
  state.counters["configurations"] = static_cast<double>(grasps.size());
  state.counters["ruled_out_share"] = static_cast<double>(ruled_out) / static_cast<double>(calls);
}
BENCHMARK_CAPTURE(BM_EnclosureBoundScene, op1_hexagon, "op1_grasp_lift.yaml")
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnclosureBoundScene, op2, "op2_avoid_two.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EnclosureBoundScene, op3, "op3_grasp_avoid.yaml")
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
