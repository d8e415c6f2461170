// runGrasp, the whole operation as a library call: every stage's output, the target
// rules, and nothing sent to the arm unless the plan is certified.
#include <ompl/util/Console.h>

#include <catch2/catch.hpp>

#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/DepthRenderer.h"
#include "cgrasp/pipeline/GraspPipeline.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {

const std::string kSource = CGRASP_SOURCE_DIR;

/// Records what it was asked to execute; reaches at once.
class RecordingExecutor : public GraspExecutor {
 public:
  ExecutionReport execute(const Scene& scene, const std::vector<Configuration>& path,
                          const Trajectory& trajectory, double delay) override {
    ++calls;
    scene_ = scene;
    path_ = path;
    duration = trajectory.duration();
    ExecutionReport r;
    r.follow.setpoints = trajectory.points.size();
    r.waited = delay;
    return r;
  }
  int calls = 0;
  double duration = 0.0;
  std::optional<Scene> scene_;
  std::vector<Configuration> path_;
};

struct Frame {
  Scene truth;
  CameraModel camera;
  DepthImage depth;
};

/// op3 rendered from the bundled overhead camera, the arm in view at the scene's start.
Frame op3Frame() {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  Frame f{loadScene(kSource + "/data/scenes/op3_grasp_avoid.yaml"),
          loadCamera(kSource + "/data/cameras/kinect_overhead.yaml"),
          {}};
  RenderOptions options;
  options.noise_sigma = 0.002;
  f.depth = renderDepth(f.camera, extrude(f.truth.objects, 0.1), options);
  drawArm(f.depth, f.camera, f.truth.arm, f.truth.start);
  return f;
}

RunRequest request(const Frame& f) {
  RunRequest r(f.depth, f.camera, f.truth.arm, f.truth.start);
  r.wrap = f.truth.wrap;
  r.squeeze = f.truth.squeeze;
  return r;
}

}  // namespace

TEST_CASE("runGrasp: op3 seen with the arm in view is grasped along a certified path") {
  const Frame f = op3Frame();
  RecordingExecutor executor;
  const RunResult r = runGrasp(request(f), executor);
  INFO(r.reason);
  REQUIRE(r.status == RunStatus::kGrasped);
  REQUIRE(r.masked_pixels > 1000);
  REQUIRE(r.objects.size() == 2);  // the foam box and the can; the arm is not an object
  // The default target is the largest footprint: the foam box.
  const ObjectCircle truth = minimumEnclosingCircle(f.truth.objects[0].outline());
  const auto& target = *std::find_if(r.objects.begin(), r.objects.end(),
                                     [&](const SceneObject& o) { return o.id == r.target; });
  const ObjectCircle seen = minimumEnclosingCircle(target.outline());
  REQUIRE((seen.center - truth.center).norm() < 0.01);
  REQUIRE(std::abs(seen.radius - truth.radius) < 0.01);
  REQUIRE(executor.calls == 1);
  // What the arm was sent is a certified path from the arm's configuration in the
  // planning scene (re-verified here by an independent problem).
  REQUIRE(executor.path_.front().kappa == f.truth.start.kappa);
  GraspProblem check(*executor.scene_);
  REQUIRE(verifyGraspPath(check, executor.path_));
  REQUIRE(r.times.object_detection > 0.0);
  REQUIRE(r.times.grasp_generation > 0.0);
  REQUIRE(r.times.path_generation > 0.0);
  REQUIRE(r.times.execution == Approx(executor.duration));
  REQUIRE(r.times.delay == Approx(1.0));
  // Obstacles are grown by the margin, the target is not.
  const SceneObject& can = executor.scene_->objects[r.objects[0].id == r.target ? 1 : 0];
  REQUIRE(minimumEnclosingCircle(can.outline()).radius >
          minimumEnclosingCircle(r.objects[r.objects[0].id == r.target ? 1 : 0].outline()).radius +
              0.009);
}

TEST_CASE("runGrasp: nearest and id choose the target; an unknown id is no_object") {
  const Frame f = op3Frame();
  RecordingExecutor executor;
  RunRequest rq = request(f);
  rq.target = TargetChoice::parse("nearest");
  RunResult r = runGrasp(rq, executor);
  // The foam box (centre 0.52 m from the base) is nearer than the can (0.89 m).
  REQUIRE(r.target == "object_1");
  rq.target = TargetChoice::parse("object_9");
  r = runGrasp(rq, executor);
  REQUIRE(r.status == RunStatus::kNoObject);
  REQUIRE(r.reason.find("object_9") != std::string::npos);
  REQUIRE_THROWS_AS(TargetChoice::parse(""), InputError);
}

TEST_CASE("runGrasp: no table, no object and not graspable send nothing to the arm") {
  const Frame f = op3Frame();
  RecordingExecutor executor;
  // No reading at all: no table.
  RunRequest blind = request(f);
  blind.depth = DepthImage(f.camera.width, f.camera.height);
  REQUIRE(runGrasp(blind, executor).status == RunStatus::kNoTable);
  // An empty table with the arm in view: nothing is an object.
  RunRequest empty = request(f);
  empty.depth = renderDepth(f.camera, {});
  drawArm(empty.depth, f.camera, f.truth.arm, f.truth.start);
  const RunResult none = runGrasp(empty, executor);
  REQUIRE(none.status == RunStatus::kNoObject);
  // The can as the target: far too small for section 3's curvature.
  RunRequest can = request(f);
  can.target = TargetChoice::parse("object_2");
  const RunResult small = runGrasp(can, executor);
  REQUIRE(small.status == RunStatus::kNotGraspable);
  REQUIRE(small.reason.find("curvature") != std::string::npos);
  REQUIRE(executor.calls == 0);
}

TEST_CASE("runGrasp on the in-process simulated arm reaches the grasp") {
  const Frame f = op3Frame();
  SimulatedArm arm(f.truth.arm, f.truth.start);
  SimulatedClock clock;
  ArmGraspExecutor executor(arm, clock);
  const RunResult r = runGrasp(request(f), executor);
  REQUIRE(r.status == RunStatus::kGrasped);
  REQUIRE(r.execution.follow.reached());
  REQUIRE(sectionTipDistance(arm.controller().measured(), r.plan.path.back()) < 0.01);
  REQUIRE(r.execution.waited == Approx(1.0));
}

TEST_CASE("runGrasp: an arm that is not where the frame says aborts, and says why") {
  const Frame f = op3Frame();
  Configuration elsewhere = f.truth.start;
  elsewhere.kappa[0] = 1.5;  // the real arm is far from the start the request gives
  SimulatedArm arm(f.truth.arm, elsewhere);
  SimulatedClock clock;
  ArmGraspExecutor executor(arm, clock);
  const RunResult r = runGrasp(request(f), executor);
  REQUIRE(r.status == RunStatus::kAborted);
  REQUIRE(r.reason.find("away_from_start") != std::string::npos);
}
