// cgrasp simulate: the paper's reach, wait and lift in physics (CONVENTIONS.md §10).
#include <ompl/util/Console.h>

#include <iomanip>
#include <iostream>
#include <memory>

#include "CliSupport.h"
#include "SimulationDrawing.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/physics/GraspSimulation.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

namespace {
struct SimulateOptions {
  std::string scene;
  std::string path;
  SimulationOptions sim;
  std::string svg;
  std::string plot;
  bool no_verify = false;
  bool json = false;
};

int runSimulate(const SimulateOptions& o) {
  requireDistinctOutputs({{"--svg", o.svg}, {"--plot", o.plot}},
                         {{"scene", o.scene}, {"path", o.path}});
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  validateSimulationOptions(o.sim);
  const Scene scene = loadScene(o.scene);
  const std::vector<Configuration> path = readConfigurations(o.path, scene.arm);
  if (path.empty()) throw InputError(o.path + ": the path has no configurations");
  if (!o.no_verify) {
    // The physics shows what a certified plan does; an uncertified one is refused as
    // `execute` refuses it, unless asked.
    GraspProblem problem(scene);
    if (!verifyGraspPath(problem, path)) {
      std::cerr << "cgrasp: " << o.path << ": the path is not a certified grasp path in " << o.scene
                << " (use --no-verify to simulate it anyway)\n";
      return kBadInput;
    }
  }
  SimulationResult r;
  try {
    r = simulateGrasp(scene, path, o.sim);
  } catch (const InputError& e) {
    throw InputError(o.path + ": " + e.what());
  }
  if (!o.svg.empty()) writeSimulationSvg(scene, r, o.svg);
  if (!o.plot.empty()) writeSimulationPlot(r, o.sim, o.plot);
  nlohmann::json out = {{"lifted", r.lifted},
                        {"rise", r.rise},
                        {"slip", r.slip},
                        {"tilt", r.tilt},
                        {"target_push", r.target_push},
                        {"max_grip_force", r.max_grip_force},
                        {"touched", r.touched},
                        {"sim_time", r.sim_time},
                        {"wall_time", r.wall_time},
                        {"execution",
                         {{"status", toString(r.execution.outcome)},
                          {"message", r.execution.message},
                          {"setpoints", r.execution.setpoints},
                          {"duration", r.execution.duration},
                          {"max_tracking_error", r.execution.max_tracking_error}}}};
  if (o.json) {
    printJson(out);
  } else {
    std::cout << std::fixed << std::setprecision(1);
    if (!r.execution.reached()) {
      std::cout << "the arm did not reach the grasp (" << toString(r.execution.outcome)
                << "): " << r.execution.message << '\n';
    }
    std::cout << (r.lifted ? "lifted" : "not lifted") << ": rise " << r.rise * 1e3 << " mm of "
              << o.sim.lift * 1e3 << ", slip " << r.slip * 1e3 << " mm, tilt "
              << r.tilt * 180.0 / 3.14159265358979323846 << " deg, pushed " << r.target_push * 1e3
              << " mm before the lift, grip up to " << r.max_grip_force << " N";
    if (!r.touched.empty()) {
      std::cout << "; touched";
      for (const auto& id : r.touched) std::cout << ' ' << id;
    }
    std::cout << "\n"
              << std::setprecision(2) << r.sim_time << " s simulated in " << r.wall_time << " s\n";
  }
  return r.lifted ? kSolved : kNoSolution;
}
}  // namespace

void addSimulateCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Reach, wait and lift in physics (MuJoCo): does the planned wrap hold?");
  cmd->add_option("--scene", o->scene, "The scene the path was planned in")->required();
  cmd->add_option("--path", o->path,
                  "Path: `cgrasp plan --json` output or a list of configurations")
      ->required();
  cmd->add_option("--delay", o->sim.delay, "Wait between reaching and lifting, s")
      ->check(rangeOf(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--lift", o->sim.lift, "Height to lift, m")
      ->check(rangeOf(1e-4, 1.0))
      ->capture_default_str();
  cmd->add_option("--grip", o->sim.grip,
                  "How far the wrapping section's circle closes during the wait, m")
      ->check(rangeOf(0.0, 0.1))
      ->capture_default_str();
  cmd->add_option("--grip-force", o->sim.grip_force_limit,
                  "The wrap stops closing once it presses the target this hard, N")
      ->check(rangeOf(0.0, 1e4))
      ->capture_default_str();
  cmd->add_option("--links", o->sim.physics.links_per_section, "Rigid links per section")
      ->check(rangeOf(1, 100))
      ->capture_default_str();
  cmd->add_option("--timestep", o->sim.physics.timestep, "Physics time step, s")
      ->check(rangeOf(1e-4, 0.02))
      ->capture_default_str();
  cmd->add_option("--svg", o->svg, "Draw the arm and objects at the key moments (SVG)");
  cmd->add_option("--plot", o->plot, "Plot height, slip and grip force over time (PNG)");
  cmd->add_flag("--no-verify", o->no_verify, "Simulate even if the path is not certified");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runSimulate(*o); });
}

namespace {
const CommandRegistration registration(32, addSimulateCommand);
}

}  // namespace cgrasp::cli
