// cgrasp plan: a collision-free path from the scene's start to a grasping configuration
// of its target (CONVENTIONS.md §5-§6), with the paper's Table II timing breakdown.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <iostream>

#include "ArmDrawing.h"
#include "CliSupport.h"
#include "PlanDrawing.h"
#include "SceneDrawing.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

namespace {
struct PlanOptions {
  std::string scene;
  std::string planner = "GraspConnect";
  double time = 1.0;
  long long seed = -1;
  std::vector<std::string> params;
  std::string checker = "exact";
  std::string svg;
  bool no_simplify = false;
  bool any_grasp = false;
  bool json = false;
};

int runPlan(const PlanOptions& o) {
  requireDistinctOutputs({{"--svg", o.svg}}, {{"scene", o.scene}});
  if (o.seed >= 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  Scene scene = loadScene(o.scene);
  const auto t0 = std::chrono::steady_clock::now();
  GraspProblemOptions options;
  if (o.checker == "fcl")
    options.checker = CheckerKind::Fcl;
  else if (o.checker != "exact")
    throw InputError("--checker: expected exact or fcl, got '" + o.checker + "'");
  options.goal.prefer_force_closure = !o.any_grasp;
  GraspProblem problem(std::move(scene), options);
  PlanRequest request;
  request.planner = o.planner;
  request.parameters = parsePlannerParameters(o.params);
  request.time = o.time;
  request.simplify = !o.no_simplify;
  const PlanResult result = planGrasp(problem, request);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json out;
  out["status"] = toString(result.status);
  out["planner"] = result.planner;
  out["planning_time"] = total;
  const GraspTimings& g = problem.timings();
  out["timings"] = {{"object_circles", g.object_circles},
                    {"grasping_configurations", g.grasping_configurations},
                    {"problem_setup", g.problem_setup},
                    {"planning", result.timings.planning},
                    {"simplification", result.timings.simplification},
                    {"verification", result.timings.verification}};
  nlohmann::json free_cases = problem.freeCases();
  out["free_grasp_cases"] = free_cases;
  if (problem.goal()) {
    // How many free goal grasps there were and how many of them are force closure (the
    // goal aims at those only, unless --any-grasp or there are none).
    out["goal_grasps"] = {{"free", problem.goal()->admittedCount()},
                          {"force_closure", problem.goal()->forceClosureCount()},
                          {"prefer_force_closure", !o.any_grasp}};
  }
  if (result.status == PlanStatus::Exact) {
    nlohmann::json circles = nlohmann::json::array();
    for (const auto& c : result.circles) {
      circles.push_back({{"center", toJson(c.center)}, {"radius", c.radius}});
    }
    nlohmann::json grasp = toJson(result.path.back());
    grasp["case"] = result.grasp_case;
    grasp["circles"] = circles;
    grasp["force_closure"] = result.force_closure;
    grasp["quality"] = result.quality;
    out["grasp"] = grasp;
    nlohmann::json path = nlohmann::json::array();
    for (const auto& q : result.path) path.push_back(toJson(q));
    out["path"] = path;
    out["path_length"] = result.length;
    if (!o.svg.empty()) {
      drawPlanFigure(o.svg, problem.scene(), result,
                     "path: " + std::to_string(result.path.size()) + " waypoints, case " +
                         std::to_string(result.grasp_case) + " (" + result.planner + ")");
    }
  } else {
    out["reason"] = result.reason;
  }
  if (o.json) {
    printJson(out);
  } else if (result.status == PlanStatus::Exact) {
    std::cout << "exact path with " << result.path.size() << " waypoints to a case-"
              << result.grasp_case << " grasp of '" << problem.scene().target << "' in "
              << total * 1e3 << " ms (" << result.planner << ")\n"
              << "grasp: "
              << (result.force_closure ? "force closure, quality " + std::to_string(result.quality)
                                       : std::string("not force closure"))
              << '\n';
    if (!o.svg.empty()) std::cout << "wrote " << o.svg << '\n';
  } else {
    std::cout << toString(result.status) << ": " << result.reason << '\n';
  }
  return result.status == PlanStatus::Exact ? kSolved : kNoSolution;
}

void addPlanCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* plan =
      app.add_subcommand("plan", "Plan a collision-free path to a grasp of the target");
  plan->add_option("--scene", o->scene, "Scene file (CONVENTIONS.md §6)")->required();
  plan->add_option("--planner", o->planner, "Planner name (see cgrasp planners)")
      ->capture_default_str();
  plan->add_option("--time", o->time, "Planning time limit, seconds")
      ->check(rangeOf(1e-6, 3600.0))
      ->capture_default_str();
  plan->add_option("--seed", o->seed, "Random seed (OMPL's global seed)")
      ->check(CLI::Range(1LL, 4294967295LL));
  plan->add_option("--param", o->params, "Planner parameter name=value (repeatable)");
  plan->add_option("--checker", o->checker, "Collision checker: exact or fcl")
      ->capture_default_str();
  plan->add_option("--svg", o->svg, "Draw the scene, grasp circles and path snapshots");
  plan->add_flag("--no-simplify", o->no_simplify, "Keep the planner's raw path");
  plan->add_flag("--any-grasp", o->any_grasp,
                 "Aim at every free grasp alike (default: prefer force-closure grasps, "
                 "highest quality first, and fall back to the others when none is free)");
  plan->add_flag("--json", o->json, "Print JSON");
  bind(plan, result, [o]() { return runPlan(*o); });
}
const CommandRegistration registration(20, addPlanCommand);
}  // namespace

}  // namespace cgrasp::cli
