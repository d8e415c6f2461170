// The physics arm behind ArmInterface behaves as §8's controller: the follower drives it
// to the end of a path, the gate refuses what is too fast, and dead time delays response.
#include <catch2/catch.hpp>

#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/physics/MujocoArm.h"

using namespace cgrasp;

namespace {
Scene emptyScene(Arm arm) {
  Scene scene(std::move(arm));
  scene.objects.push_back(SceneObject::makeCircle("far", {3.0, 3.0}, 0.05));
  scene.target = "far";
  return scene;
}
}  // namespace

TEST_CASE("the trajectory follower drives the physics arm to the end of a path") {
  const Scene scene = emptyScene(loadArm("octarm"));
  const Configuration a({0.0, 3.5, 0.0}, {0.30, 0.30, 0.40});
  const Configuration b({1.0, 3.3, 4.0}, {0.34, 0.35, 0.45});
  MujocoModel model(scene, {a, b});
  MujocoArm arm(scene.arm, model);
  SimulatedClock clock;
  TrajectoryFollower follower(arm, clock);
  const Trajectory trajectory = TimeParameterizer(scene.arm).parameterize({a, b}, 0.01);
  const FollowReport report = follower.follow(trajectory);
  INFO(report.message);
  REQUIRE(report.reached());
  REQUIRE(sectionTipDistance(report.final_state, b) < 0.05);
  // Let it settle: the servos hold the last setpoint after STOP.
  arm.advanceTo(model.time() + 2.0);
  REQUIRE(sectionTipDistance(model.armConfiguration(), b) < 1e-3);
}

TEST_CASE("the physics arm refuses a setpoint faster than the rates and flags REJECTED") {
  const Scene scene = emptyScene(loadArm("octarm"));
  const Configuration a({0.0, 3.5, 0.0}, {0.30, 0.30, 0.40});
  MujocoModel model(scene, {a});
  MujocoArm arm(scene.arm, model);
  REQUIRE(arm.configure().isOk());
  REQUIRE(arm.activate().isOk());
  arm.command() = ArmCommand{ArmCommand::Kind::kStop, 1, 0.0, a};
  REQUIRE(arm.write(0.0, 0.01).isOk());
  Configuration jump = a;
  jump.kappa[2] = 6.0;  // 6 1/m in 10 ms: far beyond 1 1/(m s)
  arm.command() = ArmCommand{ArmCommand::Kind::kSetpoint, 2, 0.0, a};
  REQUIRE(arm.write(0.01, 0.01).isOk());
  arm.command() = ArmCommand{ArmCommand::Kind::kSetpoint, 3, 0.01, jump};
  REQUIRE(arm.write(0.02, 0.01).isOk());
  REQUIRE(arm.read(0.03, 0.01).isOk());
  REQUIRE(arm.states().back().flags & wire::kRejected);
  arm.advanceTo(1.0);
  REQUIRE(std::abs(model.armConfiguration().kappa[2]) < 0.05);  // it never moved there
}

TEST_CASE("a section's dead time delays the physics arm's response") {
  Arm plain = loadArm("octarm");
  std::vector<SectionSpec> specs = plain.sections();
  for (auto& s : specs) s.dead_time = 0.3;
  const Scene scene = emptyScene(Arm("delayed", specs));
  const Configuration a({0.0, 3.5, 0.0}, {0.30, 0.30, 0.40});
  Configuration b = a;
  b.kappa[2] = 0.004;  // within one period of rate
  MujocoModel model(scene, {a, b});
  MujocoArm arm(scene.arm, model);
  REQUIRE(arm.configure().isOk());
  REQUIRE(arm.activate().isOk());
  arm.command() = ArmCommand{ArmCommand::Kind::kSetpoint, 1, 0.0, b};
  REQUIRE(arm.write(0.0, 0.01).isOk());
  arm.advanceTo(0.25);
  REQUIRE(std::abs(model.armConfiguration().kappa[2]) < 1e-4);
  arm.advanceTo(2.0);
  REQUIRE(model.armConfiguration().kappa[2] == Approx(0.004).margin(3e-4));
}
