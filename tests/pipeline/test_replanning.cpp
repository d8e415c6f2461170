// Replanning from new frames: the scripted scenes of data/scenes/replan_*.yaml rendered
// frame by frame with the arm drawn where it is measured, the run judged against the
// script's ground truth (what the arm did, not what it planned).
#include <ompl/util/Console.h>

#include <catch2/catch.hpp>

#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/perception/SceneScript.h"
#include "cgrasp/pipeline/GraspPipeline.h"
#include "cgrasp/planners/GraspPlanning.h"
#include "cgrasp/planners/GraspProblem.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "support/CliRun.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

const std::string kSource = CGRASP_SOURCE_DIR;

CameraModel camera() {
  return loadCamera(kSource + "/data/cameras/kinect_overhead.yaml");
}

/// What the camera sees at time t: the script's objects and the arm where it is.
DepthImage frameAt(const SceneScript& script, const CameraModel& cam, double t,
                   const Configuration& arm) {
  DepthImage depth = renderDepth(cam, extrude(script.at(t).objects, 0.1));
  drawArm(depth, cam, script.scene.arm, arm);
  return depth;
}

struct Replay {
  RunResult result;
  /// Every measured state, at its time since the execution began.
  std::vector<std::pair<double, Configuration>> measured;
};

/// Runs the script on the simulated arm, replanning from its frames or not.
Replay run(const SceneScript& script, bool replan) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const CameraModel cam = camera();
  const Scene& s = script.scene;
  RunRequest request(frameAt(script, cam, 0.0, s.start), cam, s.arm, s.start);
  request.wrap = s.wrap;
  request.squeeze = s.squeeze;
  if (replan) {
    request.replan.frame_period = script.period;
    request.replan.frames = [&script, cam](int index, double,
                                           const Configuration& arm) -> std::optional<DepthImage> {
      if (index >= script.frameCount()) return std::nullopt;
      return frameAt(script, cam, index * script.period, arm);
    };
  }
  SimulatedArm arm(s.arm, s.start);
  SimulatedClock clock;
  FollowerOptions follower;
  follower.record = true;
  ArmGraspExecutor executor(arm, clock, follower);
  Replay replay{runGrasp(request, executor), {}};
  for (const ExecutedSegment& segment : replay.result.segments) {
    for (const TrackedState& st : segment.follow.recording) {
      replay.measured.emplace_back(segment.start + st.time, st.measured);
    }
  }
  return replay;
}

/// Smallest clearance (m) of the measured arm from `object` as the script moves it: the
/// tube against the true outline, never grown.
double closestApproach(const SceneScript& script, const Replay& replay, const std::string& object) {
  double worst = 1e9;
  for (const auto& [t, q] : replay.measured) {
    const Scene now = script.at(t);
    Scene alone(now.arm);
    alone.objects = {now.objects[static_cast<size_t>(now.objectIndex(object))],
                     SceneObject::makeCircle("far", {5.0, 5.0}, 0.01)};
    alone.target = "far";
    worst = std::min(worst, ExactPlanarChecker(alone).margins(q).objects);
  }
  return worst;
}

/// The target margin of the final grasp against the target where the script left it.
double finalTargetMargin(const SceneScript& script, const Replay& replay, double t) {
  Scene now = script.at(t);
  now.objects = {now.targetObject()};
  return ExactPlanarChecker(now).margins(replay.result.plan.path.back()).target;
}

}  // namespace

TEST_CASE("replanning: an obstacle that slides into the path is gone round, never touched") {
  const SceneScript script = loadSceneScript(kSource + "/data/scenes/replan_obstacle_slides.yaml");
  const std::string mover = script.moves.front().object;

  // Without new frames the arm drives its first plan straight into the moved obstacle:
  // the scene is a test of replanning only if that is so.
  const Replay blind = run(script, false);
  REQUIRE(blind.result.status == RunStatus::kGrasped);
  CHECK(closestApproach(script, blind, mover) < 0.0);

  const Replay seen = run(script, true);
  INFO(seen.result.reason);
  REQUIRE(seen.result.status == RunStatus::kGrasped);
  REQUIRE(!seen.result.replans.empty());
  CHECK(seen.result.replans.front().cause.find("entered the path") != std::string::npos);
  CHECK(seen.result.replans.front().planned);
  CHECK(seen.result.segments.size() == seen.result.replans.size() + 1);
  CHECK(seen.result.frames_seen > 10);
  // The target stayed put: the replan updated the problem (its grasps kept) rather than
  // building it, and what it planned holds in a problem built afresh from its scene.
  for (const ReplanEvent& e : seen.result.replans) CHECK(e.problem_updated);
  REQUIRE(seen.result.scene.has_value());
  const GraspProblem fresh(*seen.result.scene);
  CHECK(verifyGraspPath(fresh, seen.result.plan.path));
  // What the arm did kept clear of the obstacle at every measured instant.
  CHECK(closestApproach(script, seen, mover) > 0.0);
  // And it ended on the target as it stands: touching, pressing no deeper than allowed.
  const double margin = finalTargetMargin(script, seen, script.duration);
  CHECK(margin > -script.scene.squeeze - 0.002);
  CHECK(margin < 0.005);
}

TEST_CASE("replanning: a target pushed aside is grasped where it went") {
  const SceneScript script = loadSceneScript(kSource + "/data/scenes/replan_target_pushed.yaml");
  const Replay blind = run(script, false);
  REQUIRE(blind.result.status == RunStatus::kGrasped);
  // The first plan's grasp misses the pushed target.
  CHECK(std::abs(finalTargetMargin(script, blind, script.duration)) > 0.01);

  const Replay seen = run(script, true);
  INFO(seen.result.reason);
  REQUIRE(seen.result.status == RunStatus::kGrasped);
  REQUIRE(!seen.result.replans.empty());
  CHECK(seen.result.replans.front().cause.find("the target moved") != std::string::npos);
  // A moved target has new grasps: the problem is built anew; for an obstacle, updated.
  for (const ReplanEvent& e : seen.result.replans) {
    INFO(e.cause);
    CHECK(e.problem_updated == (e.cause.find("the target moved") == std::string::npos));
  }
  REQUIRE(seen.result.scene.has_value());
  CHECK(verifyGraspPath(GraspProblem(*seen.result.scene), seen.result.plan.path));
  // The grasp reached wraps the target where the script left it.
  const double margin = finalTargetMargin(script, seen, script.duration);
  CHECK(margin > -script.scene.squeeze - 0.002);
  CHECK(margin < 0.005);
  // The other object was never touched either.
  for (const SceneObject& o : script.scene.objects) {
    if (o.id != script.scene.target) CHECK(closestApproach(script, seen, o.id) > 0.0);
  }
}

TEST_CASE("replanning: a static scene's frames change nothing") {
  SceneScript script = loadSceneScript(kSource + "/data/scenes/replan_obstacle_slides.yaml");
  script.moves.clear();
  const Replay seen = run(script, true);
  REQUIRE(seen.result.status == RunStatus::kGrasped);
  CHECK(seen.result.replans.empty());
  CHECK(seen.result.frames_seen > 10);
  // One segment, driven to its end: the first plan, never halted.
  REQUIRE(seen.result.segments.size() == 1);
  CHECK(seen.result.segments[0].follow.reached());
  const std::vector<Configuration>& driven = seen.result.segments[0].path;
  REQUIRE(driven.size() == seen.result.plan.path.size());
  CHECK((driven.back().kappa - seen.result.plan.path.back().kappa).norm() == 0.0);
}

TEST_CASE("scene scripts: bad files fail with the key") {
  const auto write = [&](const std::string& text) {
    return test::writeTempFile("cgrasp_script", ".yaml",
                               "scene: " + kSource + "/data/scenes/op3_grasp_avoid.yaml\n" + text);
  };
  CHECK_THROWS_WITH(loadSceneScript(write("period: 0\nduration: 1\n")), Catch::Contains("period"));
  CHECK_THROWS_WITH(loadSceneScript(write("period: 0.1\nduration: 1\nspeed: 2\n")),
                    Catch::Contains("speed"));
  CHECK_THROWS_WITH(
      loadSceneScript(write("period: 0.1\nduration: 1\nmoves: [{object: cup, start: 0, end: 1, "
                            "by: [0, 0]}]\n")),
      Catch::Contains("cup"));
  CHECK_THROWS_WITH(
      loadSceneScript(write("period: 0.1\nduration: 1\nmoves: [{object: can, start: 1, end: 1, "
                            "by: [0, 0]}]\n")),
      Catch::Contains("moves[0].end"));
  CHECK_THROWS_WITH(loadSceneScript(write("period: .nan\nduration: 1\n")),
                    Catch::Contains("period"));
}
