// cgrasp demo: the paper's whole autonomous operation (its operation 3: grasp and lift an
// object while avoiding another) on the bundled scene, as `cgrasp run` does it: the
// overhead Kinect's frame with the arm in view, the arm masked out, the objects detected,
// the largest taken, its grasping configurations, a certified path around the can, the
// arm driven there, a wait and the lift, in MuJoCo where cgrasp was built with it.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iomanip>
#include <iostream>
#include <memory>

#include "CliSupport.h"
#include "PlanDrawing.h"
#include "RunReport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/demo_data.h"
#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/pipeline/GraspPipeline.h"
#ifdef CGRASP_HAVE_PHYSICS
#include "cgrasp/physics/PhysicsGraspExecutor.h"
#endif

namespace cgrasp::cli {

namespace {

struct DemoOptions {
  std::string svg = "demo.svg";
  std::string trajectory = "demo_trajectory.csv";
  std::string report = "demo.html";
  std::string udp;  // host:port
  bool sim = false;
  long long seed = 1;
  bool json = false;
};

const char* backEnd(const DemoOptions& o) {
  if (!o.udp.empty()) return "the arm over UDP";
  if (o.sim) return "the simulated arm";
#ifdef CGRASP_HAVE_PHYSICS
  return "MuJoCo physics";
#else
  return "the simulated arm (cgrasp was built without MuJoCo)";
#endif
}

int runDemo(const DemoOptions& o) {
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const Scene truth = parseScene(kDemoSceneYaml, "demo.yaml", ".");
  const perception::CameraModel camera =
      perception::parseCamera(kDemoCameraYaml, "kinect_overhead.yaml");
  // The bundled frame (data/scenes/op3_depth.png holds it to 1 mm): the objects as 10 cm
  // prisms and the arm lying on the table at its start, seen by the overhead Kinect.
  perception::DepthImage depth =
      perception::renderDepth(camera, perception::extrude(truth.objects, 0.10));
  perception::drawArm(depth, camera, truth.arm, truth.start);

  RunRequest request(depth, camera, truth.arm, truth.start);
  request.wrap = truth.wrap;
  request.squeeze = truth.squeeze;
  std::unique_ptr<ArmInterface> arm;
  std::unique_ptr<FollowerClock> clock;
  std::unique_ptr<GraspExecutor> executor;
  if (!o.udp.empty()) {
    arm = std::make_unique<UdpArm>(truth.arm, parseUdpEndpoint(o.udp, "--udp"));
    const HardwareStatus configured = arm->configure();
    if (!configured.isOk()) throw InputError("--udp: " + configured.reason());
    clock = std::make_unique<SteadyClock>();
  } else {
#ifdef CGRASP_HAVE_PHYSICS
    if (!o.sim) executor = std::make_unique<PhysicsGraspExecutor>();
#endif
    if (!executor) {
      arm = std::make_unique<SimulatedArm>(truth.arm, truth.start);
      clock = std::make_unique<SimulatedClock>();
    }
  }
  FollowerOptions follower;
  follower.record = true;  // the report's measured ghost
  if (arm) executor = std::make_unique<ArmGraspExecutor>(*arm, *clock, follower);
  const RunResult result = runGrasp(request, *executor);

  if (result.plan.status == PlanStatus::Exact && result.scene) {
    drawPlanFigure(o.svg, *result.scene, result.plan, "detected objects and the planned path");
    writeTrajectoryCsv(result.trajectory, o.trajectory);
  }
  writeRunReport(o.report, request, result);
  const RunTimes& t = result.times;
  if (o.json) {
    printJson({{"status", toString(result.status)},
               {"reason", result.reason},
               {"back_end", backEnd(o)},
               {"objects", result.objects.size()},
               {"target", result.target},
               {"grasp_case", result.plan.grasp_case},
               {"force_closure", result.plan.force_closure},
               {"waypoints", result.plan.path.size()},
               {"times",
                {{"object_detection", t.object_detection},
                 {"grasp_generation", t.grasp_generation},
                 {"path_generation", t.path_generation},
                 {"execution", t.execution},
                 {"delay", t.delay},
                 {"lift", t.lift}}},
               {"svg", o.svg},
               {"trajectory", o.trajectory},
               {"report", o.report}});
    return result.succeeded() ? kSolved : kNoSolution;
  }
  std::cout << std::fixed << std::setprecision(1)
            << "cgrasp demo: the paper's operation (3), grasp and lift an object while avoiding "
               "another, on "
            << backEnd(o) << "\n  " << result.objects.size()
            << " objects detected in a 640x480 depth view with the arm in it ("
            << result.masked_pixels << " arm pixels masked); target " << result.target << "\n";
  if (result.plan.status == PlanStatus::Exact) {
    std::cout << "  grasp: case " << result.plan.grasp_case
              << (result.plan.force_closure ? " (force closure)" : "") << ", path of "
              << result.plan.path.size() << " waypoints\n";
  }
  // The back end's summary names the outcome itself ("lifted: rise ...").
  const std::string& summary = result.execution.summary;
  const std::string status = toString(result.status);
  std::cout << "  " << (summary.rfind(status, 0) == 0 ? summary : status);
  if (summary.rfind(status, 0) != 0 && !summary.empty()) std::cout << ": " << summary;
  if (!result.reason.empty() && result.reason != summary) std::cout << ": " << result.reason;
  std::cout << "\n  Table II: object detection " << t.object_detection * 1e3
            << " ms, grasp generation " << std::setprecision(2) << t.grasp_generation * 1e3
            << " ms, path generation " << t.path_generation * 1e3 << " ms, execution "
            << std::setprecision(1) << t.execution << " s, delay " << t.delay << " s, lift "
            << t.lift << " s\n";
  if (result.plan.status == PlanStatus::Exact) {
    std::cout << "  wrote " << o.svg << " (picture), " << o.trajectory << " ("
              << result.trajectory.points.size() << " setpoints at 100 Hz) and " << o.report
              << " (open it in a browser: the operation animated)\n";
  }
  return result.succeeded() ? kSolved : kNoSolution;
}

void addDemoCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo = app.add_subcommand(
      "demo", "The whole operation on the bundled scene: detect, plan, drive, wait, lift");
  demo->add_option("--svg", o->svg, "Where to write the picture")->capture_default_str();
  demo->add_option("--trajectory", o->trajectory, "Where to write the timed trajectory (CSV)")
      ->capture_default_str();
  demo->add_option("--report", o->report, "Where to write the operation's page (HTML)")
      ->capture_default_str();
  auto* udp =
      demo->add_option("--udp", o->udp, "Drive the arm whose controller listens at HOST:PORT (§8)");
  demo->add_flag("--sim", o->sim, "Drive the simulated arm, not physics (no lift)")->excludes(udp);
  demo->add_option("--seed", o->seed, "Random seed")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 4294967295LL));
  demo->add_flag("--json", o->json, "Print JSON");
  bind(demo, result, [o]() { return runDemo(*o); });
}

const CommandRegistration registration(0, addDemoCommand);

}  // namespace

}  // namespace cgrasp::cli
