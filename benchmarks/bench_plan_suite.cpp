// `cgrasp plan` end to end, in process, on a generated clutter suite (issue 15): for each
// scene, planning_time as CONVENTIONS.md §6 defines it (from the parsed scene to the final
// path: GraspProblem + planGrasp, as apps/PlanCommand.cpp times it), success within the
// time limit, the planning phase alone (`timings.planning`) for GraspConnect and
// RRTConnect with the same checker and goal, and a replan after one obstacle moves by
// 2 cm (GraspProblem::update + planGrasp seeded with the previous path).
//
//   build/benchmarks/bench_plan_suite                       # 100 scenes, seed 1, 1-12 obstacles
//   build/benchmarks/bench_plan_suite --count 100 --seed 3 --obstacles 1 12
//   build/benchmarks/bench_plan_suite --scenes DIR          # the *.yaml of `cgrasp generate`
//   build/benchmarks/bench_plan_suite --any-grasp           # as `cgrasp plan --any-grasp`
//
// Generated scenes go through the scene writer and parser first, so they are exactly what
// `cgrasp generate` writes and `cgrasp plan` reads. Each scene is planned `--repeat` times
// (default 3; the median of its runs counts), OMPL's seed set per run.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/GraspPlanning.h"
#include "cgrasp/planners/SceneGenerator.h"

using namespace cgrasp;

namespace {

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  return v[i];
}

double median(std::vector<double> v) {
  return quantile(std::move(v), 0.5);
}

struct Run {
  bool exact = false;
  std::string status, reason;
  double total = 0.0;  // planning_time of §6
  GraspTimings setup;
  PlanTimings plan;
};

// Problem options for every run: the defaults, or without the force-closure preference.
GraspProblemOptions g_problem_options;

Run planOnce(const Scene& scene, const std::string& planner, unsigned int seed,
             bool evaluate_goal = false) {
  ompl::RNG::setSeed(seed);
  Run run;
  const auto t0 = std::chrono::steady_clock::now();
  GraspProblem problem(scene, g_problem_options);
  // The planner alone: the whole goal admitted and rated before planning.
  if (evaluate_goal && problem.goal()) problem.goal()->entries();
  PlanRequest request;
  request.planner = planner;
  const PlanResult result = planGrasp(problem, request);
  run.total = seconds(t0);
  run.exact = result.status == PlanStatus::Exact;
  run.status = toString(result.status);
  run.reason = result.reason;
  run.setup = problem.timings();
  run.plan = result.timings;
  return run;
}

// The median run of `repeat` (by planning_time).
Run planMedian(const Scene& scene, const std::string& planner, int repeat, unsigned int seed) {
  std::vector<Run> runs;
  for (int r = 0; r < repeat; ++r) runs.push_back(planOnce(scene, planner, seed + 97u * r));
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.total < b.total; });
  return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int count = 100, min_obstacles = 1, max_obstacles = 12, repeat = 3;
  std::uint64_t seed = 1;
  std::string dir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--count" && i + 1 < argc) {
      count = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--obstacles" && i + 2 < argc) {
      min_obstacles = std::atoi(argv[++i]);
      max_obstacles = std::atoi(argv[++i]);
    } else if (a == "--repeat" && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--scenes" && i + 1 < argc) {
      dir = argv[++i];
    } else if (a == "--any-grasp") {
      g_problem_options.goal.prefer_force_closure = false;
    } else {
      std::fprintf(stderr,
                   "usage: bench_plan_suite [--count N] [--seed S] [--obstacles MIN MAX] "
                   "[--repeat R] [--scenes DIR] [--any-grasp]\n");
      return 2;
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::vector<Scene> scenes;
  if (!dir.empty()) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".yaml") files.push_back(e.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) scenes.push_back(loadScene(f));
  } else {
    SceneGeneratorOptions options;
    options.seed = seed;
    options.min_obstacles = min_obstacles;
    options.max_obstacles = max_obstacles;
    for (const auto& g : generateScenes(loadArm("octarm"), count, options)) {
      scenes.push_back(parseScene(sceneToYaml(g.scene, "octarm"), g.scene.source, "."));
    }
  }
  std::vector<double> total, setup, planning, simplification, verification, rrt_planning, rrt_total,
      replan, alone_gc, alone_rrt;
  size_t exact = 0, rrt_exact = 0, replans = 0, replan_exact = 0, replan_infeasible = 0,
         replan_reused = 0;
  for (size_t k = 0; k < scenes.size(); ++k) {
    const Scene& scene = scenes[k];
    const unsigned int s = static_cast<unsigned int>(1000 + k);
    const Run gc = planMedian(scene, "GraspConnect", repeat, s);
    const Run rrt = planMedian(scene, "RRTConnect", repeat, s);
    total.push_back(gc.total);
    setup.push_back(gc.setup.object_circles + gc.setup.grasping_configurations +
                    gc.setup.problem_setup);
    exact += gc.exact ? 1 : 0;
    if (scenes.size() <= 5) {  // a few named scenes: Table II's two planning operations
      const double grasp = gc.setup.object_circles + gc.setup.grasping_configurations;
      const double path =
          gc.setup.problem_setup + gc.plan.planning + gc.plan.simplification + gc.plan.verification;
      std::printf(
          "  %s: grasp generation %.3f ms, path generation %.3f ms (planning_time %.3f ms)\n",
          scene.source.c_str(), 1e3 * grasp, 1e3 * path, 1e3 * gc.total);
    }
    if (!gc.exact) {
      std::printf("  scene %zu (%s): %s: %s\n", k, scene.source.c_str(), gc.status.c_str(),
                  gc.reason.c_str());
    }
    rrt_exact += rrt.exact ? 1 : 0;
    rrt_total.push_back(rrt.total);
    if (gc.exact) {
      planning.push_back(gc.plan.planning);
      simplification.push_back(gc.plan.simplification);
      verification.push_back(gc.plan.verification);
    }
    if (rrt.exact) rrt_planning.push_back(rrt.plan.planning);
    const Run gc_alone = planOnce(scene, "GraspConnect", s, true);
    const Run rrt_alone = planOnce(scene, "RRTConnect", s, true);
    if (gc_alone.exact) alone_gc.push_back(gc_alone.plan.planning);
    if (rrt_alone.exact) alone_rrt.push_back(rrt_alone.plan.planning);

    // Replan: one obstacle (not the target) moves by 2 cm in a direction fixed by k.
    const int target = scene.targetIndex();
    std::vector<int> obstacles;
    for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
      if (o != target) obstacles.push_back(o);
    }
    if (obstacles.empty()) continue;
    ompl::RNG::setSeed(s);
    GraspProblem problem(scene, g_problem_options);
    const PlanResult first = planGrasp(problem, {});
    if (first.status != PlanStatus::Exact) continue;
    Scene moved = scene;
    SceneObject& o = moved.objects[static_cast<size_t>(obstacles[k % obstacles.size()])];
    const double angle = 2.399963 * static_cast<double>(k);  // golden angle: spread out
    const Eigen::Vector2d step = 0.02 * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    o.center += step;
    for (auto& v : o.polygon) v += step;
    const auto t0 = std::chrono::steady_clock::now();
    problem.update(moved);
    PlanRequest request;
    request.previous = first.path;
    const PlanResult again = planGrasp(problem, request);
    const double dt = seconds(t0);
    ++replans;
    if (again.status == PlanStatus::Infeasible) {
      ++replan_infeasible;  // e.g. the obstacle moved onto the start: no path exists
      continue;
    }
    replan.push_back(dt);
    replan_exact += again.status == PlanStatus::Exact ? 1 : 0;
    replan_reused += again.reused ? 1 : 0;
  }
  const double n = static_cast<double>(scenes.size());
  std::printf("scenes %zu, repeat %d (median run per scene)\n", scenes.size(), repeat);
  std::printf(
      "GraspConnect planning_time: median %.3f ms, p95 %.3f ms, max %.3f ms, "
      "success %.1f %%\n",
      1e3 * median(total), 1e3 * quantile(total, 0.95), 1e3 * quantile(total, 1.0),
      100.0 * static_cast<double>(exact) / n);
  std::printf(
      "  set-up median %.3f ms; planning %.3f ms; simplification %.3f ms; "
      "verification %.3f ms (medians)\n",
      1e3 * median(setup), 1e3 * median(planning), 1e3 * median(simplification),
      1e3 * median(verification));
  std::printf("RRTConnect planning_time: median %.3f ms, p95 %.3f ms, success %.1f %%\n",
              1e3 * median(rrt_total), 1e3 * quantile(rrt_total, 0.95),
              100.0 * static_cast<double>(rrt_exact) / n);
  std::printf(
      "planning phase (timings.planning) median: GraspConnect %.3f ms, RRTConnect "
      "%.3f ms, ratio %.2fx\n",
      1e3 * median(planning), 1e3 * median(rrt_planning), median(rrt_planning) / median(planning));
  std::printf(
      "planner alone (goal evaluated before planning) median: GraspConnect %.3f ms, "
      "RRTConnect %.3f ms, ratio %.2fx\n",
      1e3 * median(alone_gc), 1e3 * median(alone_rrt), median(alone_rrt) / median(alone_gc));
  std::printf(
      "replan after a 2 cm move: %zu replans, %zu infeasible (start hit), %zu exact "
      "of the rest, %zu reused the previous path; median %.3f ms, p95 %.3f ms\n",
      replans, replan_infeasible, replan_exact, replan_reused, 1e3 * median(replan),
      1e3 * quantile(replan, 0.95));
  return 0;
}
