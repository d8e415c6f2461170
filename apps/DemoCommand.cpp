// cgrasp demo: the paper's whole pipeline on the bundled scene (its operation 3): an
// overhead depth view of the table, object detection, grasping configurations, a
// certified path around an obstacle, and the timed trajectory sent to the arm (here a
// CSV file, or a UDP setpoint stream with --udp).
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <iomanip>
#include <iostream>

#include "CliSupport.h"
#include "PlanDrawing.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/common/Stopwatch.h"
#include "cgrasp/demo_data.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/ConvexHull.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp::cli {

namespace {
struct DemoOptions {
  std::string svg = "demo.svg";
  std::string trajectory = "demo_trajectory.csv";
  std::string udp;  // host:port
  long long seed = 1;
  bool json = false;
};

int runDemo(const DemoOptions& o) {
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const Scene truth = parseScene(kDemoSceneYaml, "demo.yaml", ".");
  const perception::CameraModel camera =
      perception::parseCamera(kDemoCameraYaml, "kinect_overhead.yaml");

  // 1. What the overhead Kinect would see: the objects as 10 cm prisms, 2 mm depth noise.
  perception::RenderOptions render;
  render.noise_sigma = 0.002;
  render.dropout = 0.02;
  const perception::DepthImage depth =
      perception::renderDepth(camera, perception::extrude(truth.objects, 0.10), render);

  // 2. Object detection, then the scene the planner sees: detected outlines only. The
  //    target is chosen from the detections by the rule of `cgrasp run --target largest`:
  //    the largest footprint (the paper's operation 3 grasps the foam box beside a can).
  const Stopwatch t_detect;
  const perception::DetectionResult detection = perception::detectObjects(depth, camera, {});
  const double detect_time = t_detect.seconds();
  Scene scene(truth.arm);
  scene.start = truth.start;
  scene.wrap = truth.wrap;
  scene.squeeze = truth.squeeze;
  scene.source = "demo (detected)";
  scene.objects = perception::toSceneObjects(detection);
  if (scene.objects.empty()) {
    std::cerr << "cgrasp: demo: no object detected\n";
    return kNoSolution;
  }
  double largest = -1.0;
  for (const auto& obj : scene.objects) {
    const double area = std::abs(perception::signedArea(obj.outline()));
    if (area > largest) {
      largest = area;
      scene.target = obj.id;
    }
  }

  // 3-4. Grasping configurations and the path.
  const Stopwatch t_plan;
  GraspProblem problem(scene);
  const PlanResult plan = planGrasp(problem, PlanRequest{});
  const double plan_time = t_plan.seconds();
  if (plan.status != PlanStatus::Exact) {
    std::cerr << "cgrasp: demo: " << plan.reason << '\n';
    return kNoSolution;
  }

  // 5. Time parameterisation and execution.
  const TimeParameterizer timer(scene.arm);
  const Trajectory trajectory = timer.parameterize(plan.path, 0.01);
  writeTrajectoryCsv(trajectory, o.trajectory);
  if (!o.udp.empty()) {
    // The arm's controller (`cgrasp arm-sim` or the real box) is driven as `execute` does.
    UdpArm arm(scene.arm, parseUdpEndpoint(o.udp, "--udp"));
    const HardwareStatus configured = arm.configure();
    if (!configured.isOk()) throw InputError("--udp: " + configured.reason());
    SteadyClock clock;
    const FollowReport report = TrajectoryFollower(arm, clock).follow(trajectory);
    if (!report.reached()) {
      std::cerr << "cgrasp: demo: execution aborted (" << toString(report.outcome)
                << "): " << report.message << '\n';
      return kNoSolution;
    }
  }

  // The picture: what was detected, the grasp circles and the arm along its path.
  drawPlanFigure(o.svg, scene, plan, "detected objects and the planned path");

  const GraspTimings& g = problem.timings();
  if (o.json) {
    printJson({{"objects", scene.objects.size()},
               {"target", scene.target},
               {"grasp_case", plan.grasp_case},
               {"waypoints", plan.path.size()},
               {"execution_time", trajectory.duration()},
               {"timings",
                {{"object_detection", detect_time},
                 {"grasp_generation", g.object_circles + g.grasping_configurations},
                 {"path_generation", plan_time - g.object_circles - g.grasping_configurations}}},
               {"svg", o.svg},
               {"trajectory", o.trajectory}});
    return kSolved;
  }
  std::cout << std::fixed << std::setprecision(1);
  std::cout << "cgrasp demo: the paper's operation (3), grasp an object while avoiding another\n"
            << "  detected " << scene.objects.size() << " objects in a 640x480 depth view; target "
            << scene.target << "\n"
            << "  grasp: case " << plan.grasp_case << ", path of " << plan.path.size()
            << " waypoints, executed in " << trajectory.duration() << " s\n"
            << "  times (paper's Table II): object detection " << detect_time * 1e3
            << " ms, grasp generation " << (g.object_circles + g.grasping_configurations) * 1e3
            << " ms, path generation "
            << (plan_time - g.object_circles - g.grasping_configurations) * 1e3 << " ms\n"
            << "  wrote " << o.svg << " (picture) and " << o.trajectory << " ("
            << trajectory.points.size() << " setpoints at 100 Hz)\n";
  return kSolved;
}

void addDemoCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* demo =
      app.add_subcommand("demo", "Detect, grasp, plan and time a trajectory on the bundled scene");
  demo->add_option("--svg", o->svg, "Where to write the picture")->capture_default_str();
  demo->add_option("--trajectory", o->trajectory, "Where to write the timed trajectory (CSV)")
      ->capture_default_str();
  demo->add_option("--udp", o->udp,
                   "Also drive the arm whose controller listens at HOST:PORT (§8)");
  demo->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  demo->add_flag("--json", o->json, "Print JSON");
  bind(demo, result, [o]() { return runDemo(*o); });
}
const CommandRegistration registration(0, addDemoCommand);
}  // namespace

}  // namespace cgrasp::cli
