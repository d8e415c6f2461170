// The paper's reach-wait-lift in physics: the shipped operation lifts its target, and
// each negative control of issue 11 fails where its positive twin (the same run with one
// thing changed back) succeeds, so that a failure cannot come from elsewhere.
#include <ompl/util/Console.h>

#include <catch2/catch.hpp>

#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/physics/GraspSimulation.h"
#include "cgrasp/planners/GraspPlanning.h"

using namespace cgrasp;

namespace {

const std::string kScenes = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/";

struct Planned {
  Scene scene;
  std::vector<Configuration> path;
};

const Planned& op1() {
  static const Planned planned = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Scene scene = loadScene(kScenes + "op1_grasp_lift.yaml");
    GraspProblem problem(scene);
    PlanResult r = planGrasp(problem, PlanRequest{});
    REQUIRE(r.status == PlanStatus::Exact);
    return Planned{scene, r.path};
  }();
  return planned;
}

/// The foam box of op1 shrunk about its enclosing circle's centre by `inset` metres.
SceneObject shrunk(const SceneObject& box, double inset) {
  const ObjectCircle c = minimumEnclosingCircle(box.outline());
  std::vector<Eigen::Vector2d> v;
  for (const auto& p : box.outline()) {
    v.push_back(c.center + (p - c.center) * (c.radius - inset) / c.radius);
  }
  SceneObject o = SceneObject::makePolygon(box.id, v);
  o.height = box.height;
  o.mass = box.mass;
  o.friction = box.friction;
  return o;
}

}  // namespace

TEST_CASE("operation 1 as shipped, planned with plan's defaults, lifts its target") {
  const SimulationResult r = simulateGrasp(op1().scene, op1().path);
  INFO("rise " << r.rise << " slip " << r.slip << " grip " << r.max_grip_force);
  REQUIRE(r.execution.reached());
  REQUIRE(r.lifted);
  REQUIRE(r.rise >= 0.04);
  REQUIRE(r.slip < 0.005);
  REQUIRE(r.max_grip_force > 1.0);
  REQUIRE(r.touched.empty());
  REQUIRE(r.sim_time == Approx(r.execution.duration + 1.0 + 2.0 + 1.0).margin(0.5));
  REQUIRE(r.snapshots.size() == 4);
  REQUIRE(!r.samples.empty());
}

TEST_CASE("negative control: a frictionless object is not lifted") {
  Scene scene = op1().scene;
  scene.objects[0].friction = 0.0;
  const SimulationResult r = simulateGrasp(scene, op1().path);
  REQUIRE(r.execution.reached());
  REQUIRE(r.max_grip_force > 1.0);  // gripped, yet nothing carries the weight
  REQUIRE_FALSE(r.lifted);
  REQUIRE(r.rise < 0.01);
}

TEST_CASE("negative control: an object far too heavy for the grip is not lifted") {
  Scene scene = op1().scene;
  scene.objects[0].mass = 30.0;
  const SimulationResult r = simulateGrasp(scene, op1().path);
  REQUIRE(r.execution.reached());
  REQUIRE_FALSE(r.lifted);
  REQUIRE(r.rise < 0.01);
}

TEST_CASE("negative control: a wrap that stops short of the object lifts nothing") {
  Scene scene = op1().scene;
  // 3 cm short: more than the 1 cm the wrap closes by during the wait, and the squeeze.
  scene.objects[0] = shrunk(scene.objects[0], 0.03);
  const SimulationResult r = simulateGrasp(scene, op1().path);
  REQUIRE(r.execution.reached());
  REQUIRE_FALSE(r.lifted);
  REQUIRE(r.max_grip_force < 0.5);
  REQUIRE(r.rise < 0.005);
}

TEST_CASE("the wrap holds only when the wait closes it: no grip, no lift") {
  SimulationOptions options;
  options.grip = 0.0;
  const SimulationResult r = simulateGrasp(op1().scene, op1().path, options);
  REQUIRE(r.execution.reached());
  // The planned squeeze of 1 cm alone pushes the box instead of gripping it.
  REQUIRE_FALSE(r.lifted);
  const SimulationResult closed = simulateGrasp(op1().scene, op1().path);
  REQUIRE(closed.lifted);
  REQUIRE(closed.max_grip_force > r.max_grip_force);
}

TEST_CASE("a wrap that holds a polygon at two vertices lifts it without tipping it") {
  // A generated scene's pentagon and its force-closure wrap. With point contacts the box
  // pivoted about a horizontal axis through its contacts: one side rose with the arm, the
  // other stayed on the table (rise 33 mm of 50, tilt 21 degrees). The soft tube's contact
  // patch resists that turn (torsional friction, docs/PHYSICS.md).
  const Scene scene = parseScene(R"(arm: octarm
start: {kappa: [-0.1089215732, 3.696219899, -1.030640644], length: [0.3907863396, 0.312093199, 0.369392916]}
wrap: 0.5
squeeze: 0
target: target
objects:
  - {id: target, polygon: [[-0.373798267, 0.3097031923], [-0.4227003287, 0.3975023945], [-0.5460690104, 0.3731806262], [-0.5458585302, 0.2416046794], [-0.4625728645, 0.1914006912]]}
)",
                                 "two_vertex_wrap.yaml", kScenes);
  GraspProblem problem(scene);
  const PlanResult plan = planGrasp(problem, PlanRequest{});
  REQUIRE(plan.status == PlanStatus::Exact);
  REQUIRE(plan.force_closure);
  const SimulationResult r = simulateGrasp(scene, plan.path);
  INFO("rise " << r.rise << " slip " << r.slip << " tilt " << r.tilt);
  REQUIRE(r.lifted);
  REQUIRE(r.tilt < 5.0 * 3.14159265358979323846 / 180.0);
}

TEST_CASE("a trajectory timed by the caller is the one simulated") {
  // Twice as slow a ramp: the run is longer by exactly the trajectory's extra duration.
  const Trajectory slow = TimeParameterizer(op1().scene.arm, 2.0).parameterize(op1().path, 0.01);
  const SimulationResult r = simulateGrasp(op1().scene, op1().path, slow, SimulationOptions{});
  REQUIRE(r.execution.duration == Approx(slow.duration()));
  REQUIRE(r.sim_time == Approx(slow.duration() + 1.0 + 2.0 + 1.0).margin(0.5));
}

TEST_CASE("a lift of zero and a longer wait are honoured") {
  SimulationOptions options;
  options.lift = 0.0;
  options.delay = 2.0;
  options.hold = 0.5;
  const SimulationResult r = simulateGrasp(op1().scene, op1().path, options);
  REQUIRE(r.sim_time == Approx(r.execution.duration + 2.0 + 2.0 + 0.5).margin(0.5));
  REQUIRE(std::abs(r.rise) < 0.003);
}

TEST_CASE("bad simulation options are one-line errors naming the option") {
  auto requireError = [](SimulationOptions o, const std::string& fragment) {
    try {
      validateSimulationOptions(o);
      FAIL("accepted: " << fragment);
    } catch (const InputError& e) {
      const std::string m = e.what();
      REQUIRE(m.find(fragment) != std::string::npos);
      REQUIRE(m.find('\n') == std::string::npos);
    }
  };
  SimulationOptions o;
  o.delay = -1.0;
  requireError(o, "--delay");
  o = {};
  o.lift = std::nan("");
  requireError(o, "--lift");
  o = {};
  o.grip = 0.2;
  requireError(o, "--grip");
  o = {};
  o.physics.links_per_section = 1;
  requireError(o, "links per section");
  o = {};
  o.physics.timestep = 0.02;  // the servos' 50 ms period needs at least 4 steps
  requireError(o, "servo period");
  o = {};
  o.physics.contact_time_constant = 0.005;  // MuJoCo needs two steps of 5 ms
  requireError(o, "contact time constant");
  o = {};
  o.grip_force_limit = 0.0;
  requireError(o, "--grip-force");
  REQUIRE_THROWS_AS(simulateGrasp(op1().scene, {}), InputError);
}
