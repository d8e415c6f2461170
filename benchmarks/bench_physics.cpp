// The physics arm's speed: the whole reach-wait-lift of operation 1 (the planned path,
// 1 s wait, 2 s lift, 1 s hold) with 5, 10 (the default) and 20 links per section, and
// stepping the model alone while the arm wraps the box. `real_time_factor` is simulated
// seconds per wall second on one core (issue 11's target: 10 or more at the default).
#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <chrono>

#include "cgrasp/physics/GraspSimulation.h"
#include "cgrasp/planners/GraspPlanning.h"

using namespace cgrasp;

namespace {
struct Op1 {
  Scene scene;
  std::vector<Configuration> path;
};

const Op1& op1() {
  static const Op1 op = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    Scene scene = loadScene(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/op1_grasp_lift.yaml");
    GraspProblem problem(scene);
    const PlanResult r = planGrasp(problem, PlanRequest{});
    return Op1{scene, r.path};
  }();
  return op;
}

void BM_GraspAndLift(benchmark::State& state) {
  SimulationOptions options;
  options.physics.links_per_section = static_cast<int>(state.range(0));
  double sim = 0.0, wall = 0.0;
  bool lifted = true;
  for (auto _ : state) {
    const SimulationResult r = simulateGrasp(op1().scene, op1().path, options);
    sim += r.sim_time;
    wall += r.wall_time;
    lifted = lifted && r.lifted;
  }
  state.counters["real_time_factor"] = sim / wall;
  state.counters["lifted"] = lifted ? 1.0 : 0.0;
  state.counters["dof"] = 2.0 * 3.0 * static_cast<double>(state.range(0)) + 7.0;
}
BENCHMARK(BM_GraspAndLift)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->Iterations(3);

// Model building alone (MJCF text, compilation): paid once per simulate.
void BM_BuildModel(benchmark::State& state) {
  PhysicsOptions options;
  options.links_per_section = static_cast<int>(state.range(0));
  for (auto _ : state) {
    MujocoModel model(op1().scene, op1().path, options);
    benchmark::DoNotOptimize(model.time());
  }
}
BENCHMARK(BM_BuildModel)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
