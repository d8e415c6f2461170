// cgrasp execute: time a planned path under the arm's rates, check it, and drive an arm
// along it (CONVENTIONS.md §8): the real one over UDP, or the in-process simulated one.
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>

#include "CliSupport.h"
#include "SignalStop.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

namespace {
struct ExecuteOptions {
  std::string scene;
  std::string path;
  double period = 0.01;
  double ramp = 0.5;
  std::string csv;
  std::string trajectory_json;
  std::string udp;
  bool sim = false;
  bool fast = false;
  std::vector<double> sim_kappa, sim_length;
  FollowerOptions follower;
  bool no_verify = false;
  bool json = false;
};

/// Runs the follower in its own thread; SIGINT/SIGTERM abort it (STOP is sent).
FollowReport drive(ArmInterface& arm, FollowerClock& clock, const FollowerOptions& options,
                   const Trajectory& trajectory) {
  SignalStop signals;
  TrajectoryFollower follower(arm, clock, options);
  follower.start(trajectory);
  // Polls the signal flag; the follower's own thread keeps the real-time pacing.
  while (!follower.waitFor(0.02)) {
    if (SignalStop::flag().load()) follower.requestStop();
  }
  return follower.wait();
}

int runExecute(const ExecuteOptions& o) {
  requireDistinctOutputs({{"--csv", o.csv}, {"--trajectory", o.trajectory_json}},
                         {{"scene", o.scene}, {"path", o.path}});
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  if (o.sim && !o.udp.empty()) throw InputError("--sim and --udp: choose one arm");
  if (o.fast && !o.sim) throw InputError("--fast needs --sim");
  const Scene scene = loadScene(o.scene);
  const std::vector<Configuration> path = readConfigurations(o.path, scene.arm);
  if (path.empty()) throw InputError(o.path + ": the path has no configurations");
  std::optional<UdpEndpoint> endpoint;
  if (!o.udp.empty()) endpoint = parseUdpEndpoint(o.udp, "--udp");
  const TimeParameterizer timer(scene.arm, o.ramp, o.follower.tracking_limit);
  const Trajectory trajectory = timer.parameterize(path, o.period);
  try {
    checkTrajectory(scene.arm, path, trajectory);
  } catch (const InputError& e) {
    throw InputError(o.path + ": " + e.what());
  }
  if (!o.no_verify) {
    // Never send a path that is not a certified solution in this scene.
    GraspProblem problem(scene);
    if (!verifyGraspPath(problem, path)) {
      std::cerr << "cgrasp: " << o.path << ": the path is not a certified grasp path in " << o.scene
                << " (use --no-verify to send it anyway)\n";
      return kBadInput;  // as `simulate` refuses it: the path given is not one to follow
    }
  }
  if (!o.csv.empty()) writeTrajectoryCsv(trajectory, o.csv);
  if (!o.trajectory_json.empty()) writeTrajectoryJson(trajectory, o.trajectory_json);
  nlohmann::json out = {{"duration", trajectory.duration()},
                        {"waypoint_times", trajectory.waypoint_times}};
  if (!o.sim && !endpoint) {
    out["status"] = "timed";
    out["setpoints"] = trajectory.points.size();
    if (o.json) {
      printJson(out);
    } else {
      std::cout << "trajectory of " << trajectory.points.size() << " setpoints, "
                << trajectory.duration() << " s (no arm given: --udp HOST:PORT or --sim)\n";
    }
    return kSolved;
  }

  std::unique_ptr<ArmInterface> arm;
  std::unique_ptr<FollowerClock> clock;
  if (o.sim) {
    Configuration start = path.front();
    if (!o.sim_kappa.empty() || !o.sim_length.empty()) {
      start = configurationFromOptions(scene.arm, o.sim_kappa, o.sim_length, {}, false, "--sim-");
    }
    arm = std::make_unique<SimulatedArm>(scene.arm, start);
    if (o.fast) {
      clock = std::make_unique<SimulatedClock>();
    } else {
      clock = std::make_unique<SteadyClock>();
    }
  } else {
    auto udp = std::make_unique<UdpArm>(scene.arm, *endpoint);
    const HardwareStatus configured = udp->configure();
    if (!configured.isOk()) throw InputError("--udp: " + configured.reason());
    arm = std::move(udp);
    clock = std::make_unique<SteadyClock>();
  }
  const FollowReport report = drive(*arm, *clock, o.follower, trajectory);
  out["status"] = toString(report.outcome);
  out["message"] = report.message;
  out["setpoints"] = report.setpoints;
  out["late_ticks"] = report.late_ticks;
  out["skipped_ticks"] = report.skipped_ticks;
  out["states"] = report.states;
  out["max_tracking_error"] = report.max_tracking_error;
  out["rms_tracking_error"] = report.rms_tracking_error;
  out["elapsed"] = report.elapsed;
  out["lateness"] = {{"median", report.latenessQuantile(0.5)},
                     {"p99", report.latenessQuantile(0.99)},
                     {"max", report.latenessQuantile(1.0)}};
  if (o.json) {
    printJson(out);
  } else if (report.reached()) {
    std::cout << std::fixed << std::setprecision(2);
    std::cout << "reached the final waypoint: " << report.setpoints << " setpoints over "
              << report.elapsed << " s, tracking error max " << std::setprecision(1)
              << report.max_tracking_error * 1e3 << " mm, rms " << report.rms_tracking_error * 1e3
              << " mm, " << report.late_ticks << " late ticks\n";
  }
  if (!report.reached()) {
    std::cerr << "cgrasp: execute: aborted (" << toString(report.outcome) << "): " << report.message
              << '\n';
    return kNoSolution;
  }
  return kSolved;
}

void addExecuteCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<ExecuteOptions>();
  CLI::App* cmd =
      app.add_subcommand("execute", "Time a planned path and drive the arm along it (UDP or sim)");
  cmd->add_option("--scene", o->scene, "The scene the path was planned in")->required();
  cmd->add_option("--path", o->path,
                  "Path: `cgrasp plan --json` output or a list of configurations")
      ->required();
  cmd->add_option("--period", o->period, "Control period, s")
      ->check(rangeOf(1e-3, 1.0))
      ->capture_default_str();
  cmd->add_option("--ramp", o->ramp, "Seconds to reach a rate limit (sets accelerations)")
      ->check(rangeOf(1e-3, 60.0))
      ->capture_default_str();
  cmd->add_option("--csv", o->csv, "Write the timed trajectory as CSV");
  cmd->add_option("--trajectory", o->trajectory_json, "Write the timed trajectory as JSON");
  cmd->add_option("--udp", o->udp, "Drive the arm whose controller listens at HOST:PORT (§8)");
  cmd->add_flag("--sim", o->sim, "Drive the in-process simulated arm (real time)");
  cmd->add_flag("--fast", o->fast, "With --sim: run in simulated time, as fast as possible");
  cmd->add_option("--sim-kappa", o->sim_kappa,
                  "With --sim: where the arm starts (default: the "
                  "path's start)")
      ->expected(1, kMaxSections);
  cmd->add_option("--sim-length", o->sim_length, "With --sim: where the arm starts")
      ->expected(1, kMaxSections);
  cmd->add_option("--tracking-limit", o->follower.tracking_limit,
                  "Largest section-tip tracking error, m")
      ->check(rangeOf(1e-4, 1.0))
      ->capture_default_str();
  cmd->add_option("--silence-timeout", o->follower.silence_timeout,
                  "Abort after this long without a STATE, s")
      ->check(rangeOf(1e-3, 60.0))
      ->capture_default_str();
  cmd->add_flag("--no-verify", o->no_verify, "Send even if the path is not certified in the scene");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runExecute(*o); });
}
const CommandRegistration registration(30, addExecuteCommand);
}  // namespace

}  // namespace cgrasp::cli
