#include "cgrasp/pipeline/GraspPipeline.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/Stopwatch.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/ConvexHull.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// Time constants a halted arm is given to come to rest before it is measured.
constexpr double kSettleTimeConstants = 2.0;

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

/// The detected object whose centroid is nearest `centroid` within `within` m, or -1.
int matchTarget(const std::vector<perception::DetectedObject>& objects,
                const Eigen::Vector2d& centroid, double within) {
  int best = -1;
  double nearest = within;
  for (size_t i = 0; i < objects.size(); ++i) {
    const double d = (objects[i].centroid - centroid).norm();
    if (d <= nearest) {
      nearest = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// The frame with the arm's body (at `arm`) masked out, detected.
perception::DetectionResult detectFrame(perception::ObjectDetector& detector,
                                        const RunRequest& request, perception::DepthImage depth,
                                        const Configuration& arm, int* masked) {
  *masked = perception::maskArm(depth, request.camera, request.arm, arm, request.arm_mask_margin);
  return detector.detect(depth);
}

std::vector<SceneObject> sceneObjects(const perception::DetectionResult& detection) {
  std::vector<SceneObject> objects = perception::toSceneObjects(detection);
  for (size_t i = 0; i < objects.size(); ++i) objects[i].height = detection.objects[i].height;
  return objects;
}

/// The planning scene: the target as seen, every other object grown by the margin.
Scene planningScene(const RunRequest& request, const std::vector<SceneObject>& objects,
                    size_t target, const Configuration& start) {
  Scene scene(request.arm);
  scene.source = "run";
  scene.start = start;
  scene.wrap = request.wrap;
  scene.squeeze = request.squeeze;
  scene.target = objects[target].id;
  for (size_t i = 0; i < objects.size(); ++i) {
    SceneObject o = objects[i];
    if (i != target && request.obstacle_margin > 0.0) {
      SceneObject grown =
          SceneObject::makePolygon(o.id, grownOutline(o.outline(), request.obstacle_margin));
      grown.height = o.height;
      o = grown;
    }
    scene.objects.push_back(o);
  }
  validateScene(scene);
  return scene;
}

/// `live` made the problem of `scene`: built the first time, then updated
/// (GraspProblem::update keeps what still holds, and rebuilds itself only when the target
/// changed). True when it was updated, not built.
bool prepareProblem(std::optional<GraspProblem>& live, const Scene& scene) {
  if (!live) {
    live.emplace(scene);
    return false;
  }
  return !live->update(scene).rebuilt;
}

/// Whether every motion of `path` is certified by `problem`'s checker and certified
/// motion validator, the ones planning uses (its goal is lazy: nothing of it is evaluated).
bool pathClear(const GraspProblem& problem, const std::vector<Configuration>& path) {
  const ompl::base::SpaceInformationPtr& si = problem.simpleSetup()->getSpaceInformation();
  ompl::base::ScopedState<> a(si), b(si);
  problem.space()->setConfiguration(a.get(), path.front());
  if (!si->isValid(a.get())) return false;
  for (size_t i = 1; i < path.size(); ++i) {
    problem.space()->setConfiguration(a.get(), path[i - 1]);
    problem.space()->setConfiguration(b.get(), path[i]);
    if (!si->checkMotion(a.get(), b.get())) return false;
  }
  return true;
}

bool pathClear(const Scene& scene, const std::vector<Configuration>& path) {
  return pathClear(GraspProblem(scene), path);
}

/// The obstacle of `scene` that blocks `path` (checked one at a time), or "an obstacle".
std::string blockingObstacle(const Scene& scene, const std::vector<Configuration>& path) {
  const int target = scene.targetIndex();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (static_cast<int>(i) == target) continue;
    Scene one = scene;
    one.objects = {scene.objects[static_cast<size_t>(target)], scene.objects[i]};
    if (!pathClear(one, path)) return scene.objects[i].id;
  }
  return "an obstacle";
}

std::string millimetres(double metres) {
  std::ostringstream os;
  os.precision(3);
  os << metres * 1000.0 << " mm";
  return os.str();
}

/// Plans in `scene` with `live` made its problem (prepareProblem): the plan, its timings
/// (an updated problem generated no grasps; its set-up is the update), or why not (status
/// and reason set). `updated` says whether the problem was updated rather than built.
bool planIn(std::optional<GraspProblem>& live, const Scene& scene, const PlanRequest& request,
            PlanResult* plan, RunTimes* times, RunStatus* status, std::string* reason,
            bool* updated) {
  *updated = prepareProblem(live, scene);
  GraspProblem& problem = *live;
  const GraspTimings& built = problem.timings();
  times->grasp_generation = *updated ? 0.0 : built.object_circles + built.grasping_configurations;
  const double setup = *updated ? built.update : built.problem_setup;
  if (!problem.goal()) {
    *status = RunStatus::kNotGraspable;
    *reason = problem.reason();
    times->path_generation = setup;
    return false;
  }
  *plan = planGrasp(problem, request);
  const PlanTimings& t = plan->timings;
  times->path_generation = setup + t.planning + t.simplification + t.verification;
  if (plan->status != PlanStatus::Exact) {
    *status = RunStatus::kNoPath;
    *reason = plan->reason.empty() ? "no certified path in time" : plan->reason;
    return false;
  }
  return true;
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
  const ReplanOptions& replan = request.replan;
  if (replan.frames && !executor.canReplan()) {
    throw InputError("--frames: this back end cannot halt and replan (use --sim or --udp)");
  }
  RunResult result;

  // Object detection, the arm masked out first: its body is never an object.
  Stopwatch detection_clock;
  perception::ObjectDetector detector(request.camera, request.detection);
  result.detection =
      detectFrame(detector, request, request.depth, request.start, &result.masked_pixels);
  result.times.object_detection = detection_clock.seconds();
  if (!result.detection.table.found) {
    result.status = RunStatus::kNoTable;
    result.reason = "no table plane in the frame";
    return result;
  }
  result.objects = sceneObjects(result.detection);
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
  Scene scene = planningScene(request, result.objects, static_cast<size_t>(target), request.start);
  result.scene = scene;

  // Grasping configurations and the path. The problem lives on: every new frame updates it
  // (the monitor's checks, replans with the target as planned) instead of building anew.
  std::optional<GraspProblem> live;
  bool updated = false;
  if (!planIn(live, scene, request.plan, &result.plan, &result.times, &result.status,
              &result.reason, &updated)) {
    return result;
  }

  // Execution: only a certified path, timed within the arm's ranges and rates.
  const TimeParameterizer timing(request.arm, request.ramp);
  result.trajectory = timing.parameterize(result.plan.path, request.period);
  checkTrajectory(request.arm, result.plan.path, result.trajectory);
  result.times.execution = result.trajectory.duration();
  if (!replan.frames) {
    result.execution = executor.execute(scene, result.plan.path, result.trajectory, request.delay);
    result.segments.push_back({0.0, result.plan.path, result.trajectory, result.execution.follow});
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

  // Execution with the camera watching: drive, and on a halt plan again from the held
  // setpoint in what the newest frame shows.
  Eigen::Vector2d target_centroid = result.detection.objects[static_cast<size_t>(target)].centroid;
  SceneObject planned_target = scene.targetObject();
  double segment_start = 0.0;
  int last_frame = 0;
  std::optional<Scene> seen;  // the scene that made the monitor halt
  std::vector<SceneObject> seen_objects;
  Eigen::Vector2d seen_centroid = target_centroid;
  std::string cause;
  const ExecutedSegment* segment = nullptr;
  // One new frame, if one is due at `now`: the scene it shows (target matched by its
  // centroid), or nothing when no frame is due or it gives no evidence to act on.
  struct Look {
    Scene scene;
    std::vector<SceneObject> objects;
    Eigen::Vector2d centroid;
  };
  const auto look = [&](double now, const Configuration& arm) -> std::optional<Look> {
    const int due = static_cast<int>(std::floor(now / replan.frame_period + 1e-9));
    if (due <= last_frame) return std::nullopt;
    last_frame = due;  // frames missed while the monitor worked are skipped, not queued
    const std::optional<perception::DepthImage> frame = replan.frames(due, now, arm);
    if (!frame) return std::nullopt;
    ++result.frames_seen;
    int masked = 0;
    const perception::DetectionResult d = detectFrame(detector, request, *frame, arm, &masked);
    if (!d.table.found) return std::nullopt;  // a bad frame: go on with the last good one
    const int ti = matchTarget(d.objects, target_centroid, replan.target_match);
    if (ti < 0) return std::nullopt;  // the target hidden or gone: nothing to act on
    Look seen_now{Scene(request.arm), sceneObjects(d), d.objects[static_cast<size_t>(ti)].centroid};
    try {
      seen_now.scene = planningScene(request, seen_now.objects, static_cast<size_t>(ti), arm);
    } catch (const InputError&) {
      return std::nullopt;  // a degenerate outline in this frame: wait for the next
    }
    return seen_now;
  };
  // A target within the tolerance of where it was planned is taken as planned, as the
  // monitor judges the path: the problem is then updated, its grasps kept, not rebuilt. Its
  // centroid stays the planned one, so that drift adds up to the tolerance.
  const auto keepPlannedTarget = [&](Look* now) {
    if ((now->centroid - target_centroid).norm() > replan.target_tolerance) return;
    SceneObject kept = planned_target;
    kept.id = now->scene.target;
    now->scene.objects[static_cast<size_t>(now->scene.targetIndex())] = kept;
    now->centroid = target_centroid;
  };
  const auto judgeFrame = [&](double t, const Configuration& setpoint,
                              const Configuration& measured) {
    std::optional<Look> now = look(segment_start + t, measured);
    if (!now) return true;
    const double moved = (now->centroid - target_centroid).norm();
    if (moved > replan.target_tolerance) {
      cause = "the target moved " + millimetres(moved);
    } else {
      // The rest of the path, from where the arm is, among the obstacles as they are now,
      // with the target as planned (it has not moved beyond the tolerance).
      keepPlannedTarget(&*now);
      std::vector<Configuration> rest{measured, setpoint};
      for (size_t i = 0; i < segment->path.size(); ++i) {
        if (segment->trajectory.waypoint_times[i] > t) rest.push_back(segment->path[i]);
      }
      prepareProblem(live, now->scene);
      if (pathClear(*live, rest)) return true;
      cause = blockingObstacle(now->scene, rest) + " entered the path";
    }
    seen = std::move(now->scene);
    seen_objects = std::move(now->objects);
    seen_centroid = now->centroid;
    return false;
  };
  FollowMonitor monitor = [&](double t, const Configuration& setpoint,
                              const Configuration& measured) {
    const Stopwatch watch;
    const int frames_before = result.frames_seen;
    const bool go_on = judgeFrame(t, setpoint, measured);
    if (result.frames_seen > frames_before) {
      const double spent = watch.seconds();
      result.frame_check_max = std::max(result.frame_check_max, spent);
      result.frame_check_total += spent;
    }
    return go_on;
  };

  std::vector<Configuration> path = result.plan.path;
  Trajectory trajectory = result.trajectory;
  FollowReport total;
  for (;;) {
    result.segments.push_back({segment_start, path, trajectory, FollowReport{}});
    segment = &result.segments.back();
    FollowReport follow = executor.drive(trajectory, monitor);
    result.segments.back().follow = follow;
    total.setpoints += follow.setpoints;
    total.states += follow.states;
    total.max_tracking_error = std::max(total.max_tracking_error, follow.max_tracking_error);
    total.outcome = follow.outcome;
    total.message = follow.message;
    total.final_state = follow.final_state;
    total.last_setpoint = follow.last_setpoint;
    total.duration += follow.reached() ? follow.duration : follow.halted_at;
    result.execution.follow = total;
    if (follow.reached()) break;
    if (follow.outcome != FollowOutcome::kHalted) {
      result.status = RunStatus::kAborted;
      result.reason = std::string(toString(follow.outcome)) + ": " + follow.message;
      return result;
    }
    // STOP holds the arm where it is, behind its last setpoint (it lags them): give it time
    // to come to rest, then plan from where it is measured.
    double lag = 0.0;
    for (int i = 0; i < request.arm.sectionCount(); ++i)
      lag = std::max(lag, request.arm.section(i).time_constant);
    const double settled = executor.hold(kSettleTimeConstants * lag);
    ReplanEvent event;
    event.time = segment_start + follow.halted_at;
    event.settle = settled;
    event.frame = last_frame;
    event.cause = cause;
    segment_start = event.time + settled;
    const Configuration from = executor.measuredState().value_or(follow.final_state);
    Scene next = *seen;
    next.start = from;
    // No path from here yet (the obstacle may be passing through): hold, keep looking,
    // and plan again on every new frame, for up to wait_limit.
    RunTimes times;
    RunStatus status = RunStatus::kNoPath;
    PlanResult plan;
    bool planned = false;
    double waited = 0.0;
    const bool allowed = static_cast<int>(result.replans.size()) < replan.max_replans;
    // While holding, each attempt gets at most a frame period: a newer frame is due then.
    PlanRequest retry = request.plan;
    while (allowed) {
      planned = planIn(live, next, retry, &plan, &times, &status, &why, &updated);
      retry.time = std::min(request.plan.time, replan.frame_period);
      event.path_generation += times.path_generation;
      event.problem_updated = updated;
      if (planned || waited >= replan.wait_limit) break;
      const double step = executor.hold(replan.frame_period);
      waited += step;
      segment_start += step;
      if (std::optional<Look> now = look(segment_start, from)) {
        keepPlannedTarget(&*now);
        next = std::move(now->scene);
        next.start = from;
        seen_objects = std::move(now->objects);
        seen_centroid = now->centroid;
      }
    }
    event.waited = waited;
    event.planned = planned;
    result.replans.push_back(event);
    if (!planned) {
      result.status = RunStatus::kNoPath;
      std::ostringstream os;
      os.precision(3);
      os << "replanning at t = " << event.time << " s (" << event.cause << "): ";
      if (!allowed) {
        os << "more than " << replan.max_replans << " replans";
      } else {
        os << why << " (still so after waiting " << waited << " s)";
      }
      result.reason = os.str();
      return result;
    }
    scene = next;
    result.objects = seen_objects;
    planned_target = scene.targetObject();
    target_centroid = seen_centroid;
    result.scene = scene;
    result.target = scene.target;
    result.plan = plan;
    path = plan.path;
    trajectory = timing.parameterize(path, request.period);
    checkTrajectory(request.arm, path, trajectory);
    result.trajectory = trajectory;
  }
  result.times.execution = total.duration;
  result.execution.waited = executor.hold(request.delay);
  result.times.delay = result.execution.waited;
  result.execution.summary = "reached the grasp and held it";
  result.status = RunStatus::kGrasped;
  return result;
}

}  // namespace cgrasp
