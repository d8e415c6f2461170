// cgrasp execute: time a planned path under the arm's rate limits and send it to the arm
// (a CSV trajectory file, and/or a UDP setpoint stream to its controller).
#include <ompl/util/Console.h>

#include <iostream>

#include "CliSupport.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/kinematics/InputError.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

namespace {
struct ExecuteOptions {
  std::string scene;
  std::string path;
  double period = 0.01;
  double ramp = 0.5;
  std::string csv;
  std::string udp;
  bool no_verify = false;
  bool json = false;
};

int runExecute(const ExecuteOptions& o) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const Scene scene = loadScene(o.scene);
  const std::vector<Configuration> path = readConfigurations(o.path, scene.arm);
  if (path.empty()) throw InputError(o.path + ": the path has no configurations");
  if (!o.no_verify) {
    // Never send a path that is not a certified solution in this scene.
    GraspProblem problem(scene);
    if (!verifyGraspPath(problem, path)) {
      std::cerr << "cgrasp: " << o.path << ": the path is not a certified grasp path in " << o.scene
                << " (use --no-verify to send it anyway)\n";
      return kNoSolution;
    }
  }
  const TimeParameterizer timer(scene.arm, o.ramp);
  const Trajectory trajectory = timer.parameterize(path, o.period);
  if (!o.csv.empty()) CsvTrajectoryWriter(o.csv).send(trajectory);
  if (!o.udp.empty()) {
    const auto colon = o.udp.rfind(':');
    int port = 0;
    try {
      port = colon == std::string::npos ? 0 : std::stoi(o.udp.substr(colon + 1));
    } catch (const std::exception&) {
    }
    if (port <= 0) throw InputError("--udp: expected HOST:PORT, got '" + o.udp + "'");
    UdpSetpointStreamer(o.udp.substr(0, colon), port).send(trajectory);
  }
  nlohmann::json out = {{"duration", trajectory.duration()},
                        {"setpoints", trajectory.points.size()},
                        {"waypoint_times", trajectory.waypoint_times}};
  if (o.json) {
    printJson(out);
  } else {
    std::cout << "trajectory of " << trajectory.points.size() << " setpoints, "
              << trajectory.duration() << " s\n";
  }
  return kSolved;
}

void addExecuteCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<ExecuteOptions>();
  CLI::App* cmd = app.add_subcommand("execute", "Time a planned path and send it to the arm");
  cmd->add_option("--scene", o->scene, "The scene the path was planned in")->required();
  cmd->add_option("--path", o->path,
                  "Path: `cgrasp plan --json` output or a list of configurations")
      ->required();
  cmd->add_option("--period", o->period, "Control period, s")->capture_default_str();
  cmd->add_option("--ramp", o->ramp, "Seconds to reach a rate limit (sets accelerations)")
      ->capture_default_str();
  cmd->add_option("--csv", o->csv, "Write the timed trajectory as CSV");
  cmd->add_option("--udp", o->udp, "Stream setpoints in real time to HOST:PORT");
  cmd->add_flag("--no-verify", o->no_verify, "Send even if the path is not certified in the scene");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runExecute(*o); });
}
const CommandRegistration registration(30, addExecuteCommand);
}  // namespace

}  // namespace cgrasp::cli
