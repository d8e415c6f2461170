#include "cgrasp/pipeline/GraspPipeline.h"

#include <cmath>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/Stopwatch.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/ConvexHull.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The chosen target's index in `objects`, or -1 (reason set).
int chooseTarget(const TargetChoice& choice, const std::vector<perception::DetectedObject>& objects,
                 std::string* reason) {
  int best = -1;
  for (size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    switch (choice.rule) {
      case TargetChoice::Rule::kId:
        if (o.id == choice.id) best = static_cast<int>(i);
        break;
      case TargetChoice::Rule::kLargest:
        if (best < 0 || o.area > objects[static_cast<size_t>(best)].area)
          best = static_cast<int>(i);
        break;
      case TargetChoice::Rule::kNearest:
        if (best < 0 || o.centroid.norm() < objects[static_cast<size_t>(best)].centroid.norm()) {
          best = static_cast<int>(i);
        }
        break;
    }
  }
  if (best < 0) *reason = "no detected object has id '" + choice.id + "'";
  return best;
}

}  // namespace

const char* toString(RunStatus status) {
  switch (status) {
    case RunStatus::kGrasped:
      return "grasped";
    case RunStatus::kLifted:
      return "lifted";
    case RunStatus::kNoTable:
      return "no_table";
    case RunStatus::kNoObject:
      return "no_object";
    case RunStatus::kNotGraspable:
      return "not_graspable";
    case RunStatus::kNoPath:
      return "no_path";
    case RunStatus::kAborted:
      return "aborted";
    case RunStatus::kNotLifted:
      return "not_lifted";
  }
  return "unknown";
}

TargetChoice TargetChoice::parse(const std::string& text) {
  if (text.empty()) throw InputError("--target: expected nearest, largest or an object id");
  TargetChoice c;
  if (text == "largest") {
    c.rule = Rule::kLargest;
  } else if (text == "nearest") {
    c.rule = Rule::kNearest;
  } else {
    c.rule = Rule::kId;
    c.id = text;
  }
  return c;
}

std::vector<Eigen::Vector2d> grownOutline(const std::vector<Eigen::Vector2d>& outline,
                                          double margin) {
  // 16 directions: the hull's edges lie outside the true offset by at most
  // margin (1 / cos(pi / 16) - 1), under 2 %.
  std::vector<Eigen::Vector2d> points;
  for (const auto& v : outline) {
    for (int k = 0; k < 16; ++k) {
      const double a = 2.0 * kPi * k / 16;
      points.push_back(v + margin / std::cos(kPi / 16) * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  }
  return perception::convexHull(points);
}

void validateRunRequest(const RunRequest& r) {
  const auto check = requireOption;
  check(r.obstacle_margin, r.obstacle_margin >= 0.0 && r.obstacle_margin < 0.2, "--margin",
        "must be in [0, 0.2) m");
  check(r.arm_mask_margin, r.arm_mask_margin >= 0.0 && r.arm_mask_margin < 0.2, "--arm-mask-margin",
        "must be in [0, 0.2) m");
  check(r.delay, r.delay >= 0.0, "--delay", "must be a number >= 0");
  check(r.period, r.period > 0.0, "--period", "must be positive");
  check(r.ramp, r.ramp > 0.0, "--ramp", "must be positive");
  if (r.depth.width != r.camera.width || r.depth.height != r.camera.height) {
    std::ostringstream os;
    os << "--depth: the frame is " << r.depth.width << " x " << r.depth.height << ", the camera "
       << r.camera.source << " says " << r.camera.width << " x " << r.camera.height;
    throw InputError(os.str());
  }
}

RunResult runGrasp(const RunRequest& request, GraspExecutor& executor) {
  validateRunRequest(request);
  RunResult result;

  // Object detection, the arm masked out first: its body is never an object.
  Stopwatch detection_clock;
  perception::DepthImage depth = request.depth;
  result.masked_pixels = perception::maskArm(depth, request.camera, request.arm, request.start,
                                             request.arm_mask_margin);
  result.detection = perception::detectObjects(depth, request.camera, request.detection);
  result.times.object_detection = detection_clock.seconds();
  if (!result.detection.table.found) {
    result.status = RunStatus::kNoTable;
    result.reason = "no table plane in the frame";
    return result;
  }
  result.objects = perception::toSceneObjects(result.detection);
  for (size_t i = 0; i < result.objects.size(); ++i) {
    result.objects[i].height = result.detection.objects[i].height;
  }
  if (result.objects.empty()) {
    result.status = RunStatus::kNoObject;
    result.reason = "nothing on the table but the arm";
    return result;
  }
  std::string why;
  const int target = chooseTarget(request.target, result.detection.objects, &why);
  if (target < 0) {
    result.status = RunStatus::kNoObject;
    result.reason = why;
    return result;
  }
  result.target = result.objects[static_cast<size_t>(target)].id;

  // The planning scene: the target as seen, every other object grown by the margin.
  Scene scene(request.arm);
  scene.source = "run";
  scene.start = request.start;
  scene.wrap = request.wrap;
  scene.squeeze = request.squeeze;
  scene.target = result.target;
  for (size_t i = 0; i < result.objects.size(); ++i) {
    SceneObject o = result.objects[i];
    if (static_cast<int>(i) != target && request.obstacle_margin > 0.0) {
      SceneObject grown =
          SceneObject::makePolygon(o.id, grownOutline(o.outline(), request.obstacle_margin));
      grown.height = o.height;
      o = grown;
    }
    scene.objects.push_back(o);
  }
  validateScene(scene);
  result.scene = scene;

  // Grasping configurations and the path.
  GraspProblem problem(scene);
  result.times.grasp_generation =
      problem.timings().object_circles + problem.timings().grasping_configurations;
  if (!problem.goal()) {
    result.status = RunStatus::kNotGraspable;
    result.reason = problem.reason();
    result.times.path_generation = problem.timings().problem_setup;
    return result;
  }
  result.plan = planGrasp(problem, request.plan);
  const PlanTimings& t = result.plan.timings;
  result.times.path_generation =
      problem.timings().problem_setup + t.planning + t.simplification + t.verification;
  if (result.plan.status != PlanStatus::Exact) {
    result.status = RunStatus::kNoPath;
    result.reason = result.plan.reason.empty() ? "no certified path in time" : result.plan.reason;
    return result;
  }

  // Execution: only a certified path, timed within the arm's ranges and rates.
  result.trajectory =
      TimeParameterizer(request.arm, request.ramp).parameterize(result.plan.path, request.period);
  checkTrajectory(request.arm, result.plan.path, result.trajectory);
  result.times.execution = result.trajectory.duration();
  result.execution = executor.execute(scene, result.plan.path, result.trajectory, request.delay);
  if (!result.execution.follow.reached()) {
    result.status = RunStatus::kAborted;
    result.reason = std::string(toString(result.execution.follow.outcome)) + ": " +
                    result.execution.follow.message;
    return result;
  }
  result.times.delay = result.execution.waited;
  result.times.lift = result.execution.lift_time;
  if (result.execution.lifted.has_value()) {
    result.status = *result.execution.lifted ? RunStatus::kLifted : RunStatus::kNotLifted;
    if (!*result.execution.lifted) result.reason = result.execution.summary;
  } else {
    result.status = RunStatus::kGrasped;
  }
  return result;
}

}  // namespace cgrasp
