// cgrasp run: the paper's whole autonomous operation (CONVENTIONS.md §11): a depth frame
// in, the target detected, grasped along a certified path on the chosen arm, lifted where
// the back end can, with Table II's times.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "CliSupport.h"
#include "RunReport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/pipeline/GraspPipeline.h"
#ifdef CGRASP_HAVE_PHYSICS
#include "cgrasp/physics/PhysicsGraspExecutor.h"
#endif

namespace cgrasp::cli {

namespace {
struct RunOptions {
  std::string depth, camera, arm = "octarm", target = "largest", udp, scene_out, frames;
  double frame_period = 1.0 / 30.0;
  std::vector<double> start_kappa, start_length;
  double wrap = 1.0, squeeze = 0.0, margin = 0.01, delay = 1.0, time = 1.0;
  bool sim = false, physics = false, json = false;
  long long seed = -1;
  FollowerOptions follower;
  std::string report;
};

nlohmann::json objectJson(const SceneObject& o) {
  nlohmann::json polygon = nlohmann::json::array();
  for (const auto& v : o.outline()) polygon.push_back(toJson(v));
  const ObjectCircle c = minimumEnclosingCircle(o.outline());
  return {{"id", o.id},
          {"polygon", polygon},
          {"height", o.height},
          {"circle", {{"center", toJson(c.center)}, {"radius", c.radius}}}};
}

nlohmann::json resultJson(const RunResult& r) {
  nlohmann::json out = {{"status", toString(r.status)}};
  if (!r.reason.empty()) out["reason"] = r.reason;
  if (!r.target.empty()) out["target"] = r.target;
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : r.objects) objects.push_back(objectJson(o));
  out["objects"] = objects;
  out["masked_arm_pixels"] = r.masked_pixels;
  if (r.plan.status == PlanStatus::Exact) {
    nlohmann::json circles = nlohmann::json::array();
    for (const auto& c : r.plan.circles) {
      circles.push_back({{"center", toJson(c.center)}, {"radius", c.radius}});
    }
    nlohmann::json grasp = toJson(r.plan.path.back());
    grasp["case"] = r.plan.grasp_case;
    grasp["circles"] = circles;
    grasp["force_closure"] = r.plan.force_closure;
    grasp["quality"] = r.plan.quality;
    out["grasp"] = grasp;
    nlohmann::json path = nlohmann::json::array();
    for (const auto& q : r.plan.path) path.push_back(toJson(q));
    out["path"] = path;
  }
  if (r.execution.follow.setpoints > 0) {
    out["execution"] = {{"status", toString(r.execution.follow.outcome)},
                        {"setpoints", r.execution.follow.setpoints},
                        {"max_tracking_error", r.execution.follow.max_tracking_error},
                        {"summary", r.execution.summary}};
  }
  if (!r.replans.empty() || r.frames_seen > 0) {
    nlohmann::json replans = nlohmann::json::array();
    for (const ReplanEvent& e : r.replans) {
      replans.push_back({{"time", e.time},
                         {"frame", e.frame},
                         {"cause", e.cause},
                         {"planned", e.planned},
                         {"path_generation", e.path_generation},
                         {"problem", e.problem_updated ? "updated" : "rebuilt"}});
    }
    out["frames_seen"] = r.frames_seen;
    out["frame_check"] = {{"max", r.frame_check_max},
                          {"mean", r.frames_seen > 0 ? r.frame_check_total / r.frames_seen : 0.0}};
    out["replans"] = replans;
  }
  const RunTimes& t = r.times;
  out["times"] = {{"object_detection", t.object_detection},
                  {"grasp_generation", t.grasp_generation},
                  {"path_generation", t.path_generation},
                  {"execution", t.execution},
                  {"delay", t.delay},
                  {"lift", t.lift}};
  return out;
}

void printTableTwo(const RunResult& r) {
  const RunTimes& t = r.times;
  std::cout << std::fixed << std::setprecision(1) << toString(r.status);
  if (!r.target.empty()) std::cout << " (target " << r.target << ")";
  if (!r.reason.empty()) std::cout << ": " << r.reason;
  std::cout << "\nTable II: object detection " << t.object_detection * 1e3
            << " ms, grasp generation " << std::setprecision(2) << t.grasp_generation * 1e3
            << " ms, path generation " << t.path_generation * 1e3 << " ms, execution "
            << std::setprecision(1) << t.execution << " s, delay " << t.delay << " s, lift "
            << t.lift << " s\n";
  if (r.frames_seen > 0) {
    std::cout << std::setprecision(2) << r.frames_seen << " new frames seen (checked in "
              << r.frame_check_total / r.frames_seen * 1e3 << " ms each, at most "
              << r.frame_check_max * 1e3 << " ms), " << r.replans.size() << " replans";
    for (const ReplanEvent& e : r.replans) {
      std::cout << "; at " << e.time << " s " << e.cause << ", "
                << (e.planned ? "new path in " : "no path after ") << e.path_generation * 1e3
                << " ms (problem " << (e.problem_updated ? "updated" : "rebuilt") << ")";
    }
    std::cout << '\n';
  }
}

/// The depth frames of a folder (PNG, PGM, PFM), in name order.
std::vector<std::string> frameFiles(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw InputError("--frames: " + dir + " is not a folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".png" || ext == ".pgm" || ext == ".pfm") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError("--frames: " + dir + " holds no .png, .pgm or .pfm frame");
  return files;
}

/// The --report page: what was detected, planned in, planned and executed.
int runRun(const RunOptions& o) {
  requireDistinctOutputs({{"--report", o.report}, {"--scene-out", o.scene_out}},
                         {{"depth image", o.depth}, {"camera file", o.camera}});
  if (o.seed >= 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const int backends = (o.sim ? 1 : 0) + (o.physics ? 1 : 0) + (o.udp.empty() ? 0 : 1);
  if (backends != 1) throw InputError("choose one arm: --sim, --physics or --udp HOST:PORT");
#ifndef CGRASP_HAVE_PHYSICS
  if (o.physics) throw InputError("--physics: this cgrasp was built without MuJoCo");
#endif
  if (!o.report.empty() && loadArm(o.arm).isSpatial()) {
    throw InputError("--report: the viewer draws planar arms only");
  }
  const perception::CameraModel camera = perception::loadCamera(o.camera);
  std::vector<std::string> frames;
  if (!o.frames.empty()) {
    frames = frameFiles(o.frames);
    if (o.physics)
      throw InputError("--frames: the physics back end cannot replan (use --sim or --udp)");
  }
  if (o.depth.empty() && frames.empty()) throw InputError("--depth: a depth frame is required");
  const std::string first = o.depth.empty() ? frames.front() : o.depth;
  RunRequest request(perception::readDepthImage(first, camera.depth_scale), camera, loadArm(o.arm),
                     Configuration());
  if (!frames.empty()) {
    request.replan.frame_period = o.frame_period;
    const double scale = camera.depth_scale;
    request.replan.frames = [frames, scale](
                                int index, double,
                                const Configuration&) -> std::optional<perception::DepthImage> {
      if (index < 0 || static_cast<size_t>(index) >= frames.size()) return std::nullopt;
      return perception::readDepthImage(frames[static_cast<size_t>(index)], scale);
    };
  }
  request.target = TargetChoice::parse(o.target);
  request.wrap = o.wrap;
  request.squeeze = o.squeeze;
  request.obstacle_margin = o.margin;
  request.delay = o.delay;
  request.plan.time = o.time;

  std::unique_ptr<ArmInterface> arm;
  std::unique_ptr<FollowerClock> clock;
  std::unique_ptr<GraspExecutor> executor;
  const bool start_given = !o.start_kappa.empty() || !o.start_length.empty();
  if (!o.udp.empty()) {
    auto udp = std::make_unique<UdpArm>(request.arm, parseUdpEndpoint(o.udp, "--udp"));
    const HardwareStatus configured = udp->configure();
    if (!configured.isOk()) throw InputError("--udp: " + configured.reason());
    if (!start_given) {
      // The measured state is where the arm is: wait for the first STATE.
      SteadyClock wait;
      const double until = wait.now() + o.follower.connect_timeout;
      while (!udp->latestState() && wait.now() < until) {
        udp->read(wait.now(), 0.01);
        wait.sleepUntil(wait.now() + 0.01);
      }
      if (!udp->latestState()) throw InputError("--udp: no STATE from the arm to start from");
      request.start = udp->latestState()->q;
    }
    arm = std::move(udp);
    clock = std::make_unique<SteadyClock>();
  }
  if (start_given || o.udp.empty()) {
    request.start =
        configurationFromOptions(request.arm, o.start_kappa, o.start_length, {}, false, "--start-");
  }
  if (o.sim) {
    arm = std::make_unique<SimulatedArm>(request.arm, request.start);
    clock = std::make_unique<SimulatedClock>();
  }
  if (arm) {
    FollowerOptions follower = o.follower;
    follower.record = follower.record || !o.report.empty();  // the report's measured ghost
    executor = std::make_unique<ArmGraspExecutor>(*arm, *clock, follower);
  }
#ifdef CGRASP_HAVE_PHYSICS
  if (o.physics) executor = std::make_unique<PhysicsGraspExecutor>();
#endif
  const RunResult result = runGrasp(request, *executor);
  if (!o.scene_out.empty() && result.scene) {
    writeSceneFile(o.scene_out, *result.scene, o.arm, "cgrasp run: the planning scene");
  }
  if (!o.report.empty()) writeRunReport(o.report, request, result);
  if (o.json) {
    printJson(resultJson(result));
  } else {
    printTableTwo(result);
    if (!result.execution.summary.empty()) std::cout << result.execution.summary << '\n';
  }
  return result.succeeded() ? kSolved : kNoSolution;
}
}  // namespace

void addRunCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "The whole operation: detect, choose the target, plan, execute, wait, lift (§11)");
  cmd->add_option("--depth", o->depth, "Depth frame (16-bit PNG or PGM, or PFM)");
  cmd->add_option("--frames", o->frames,
                  "Folder of frames seen while the arm moves, in name order, one per "
                  "--frame-period (the first is planned on unless --depth): replan on change");
  cmd->add_option("--frame-period", o->frame_period, "s between the frames of --frames")
      ->check(rangeOf(1e-3, 60.0))
      ->capture_default_str();
  cmd->add_option("--camera", o->camera, "Camera file (docs/PERCEPTION.md)")->required();
  cmd->add_option("--arm", o->arm, "Built-in arm name or arm file")->capture_default_str();
  cmd->add_option("--start-kappa", o->start_kappa, "The arm's curvatures now, 1/m")
      ->expected(1, kMaxSections);
  cmd->add_option("--start-length", o->start_length, "The arm's lengths now, m")
      ->expected(1, kMaxSections);
  cmd->add_option("--target", o->target, "nearest, largest (footprint area) or an object id")
      ->capture_default_str();
  cmd->add_option("--wrap", o->wrap, "Wrap coefficient a in (0, 2]")->capture_default_str();
  cmd->add_option("--squeeze", o->squeeze, "How far the grasp may press into the target, m")
      ->capture_default_str();
  cmd->add_option("--margin", o->margin, "Obstacles' outlines are grown by this much, m")
      ->capture_default_str();
  cmd->add_option("--delay", o->delay, "Wait at the grasp before lifting, s")
      ->check(rangeOf(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--time", o->time, "Planning time limit, s")
      ->check(rangeOf(1e-6, 3600.0))
      ->capture_default_str();
  // Planning draws random numbers: a seed makes a run repeatable (tests, bug reports).
  cmd->add_option("--seed", o->seed, "Random seed (OMPL's global seed), as for plan")
      ->check(CLI::Range(1LL, 4294967295LL));
  cmd->add_flag("--sim", o->sim, "Execute on the in-process simulated arm (simulated time)");
  cmd->add_flag("--physics", o->physics, "Execute, wait and lift in physics (MuJoCo)");
  cmd->add_option("--udp", o->udp, "Execute on the arm whose controller listens at HOST:PORT");
  cmd->add_option("--scene-out", o->scene_out,
                  "Write the planning scene (detected objects, obstacles grown) as YAML");
  cmd->add_option("--report", o->report,
                  "Write an HTML page animating the operation (docs/VIEWER.md)");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runRun(*o); });
}

namespace {
const CommandRegistration registration(35, addRunCommand);
}

}  // namespace cgrasp::cli
