/// \file GraspPipeline.h
/// The paper's autonomous operation in one call (Sec. VI, Table II; CONVENTIONS.md §11):
/// a depth frame in; the arm's own body masked out of it; the objects detected; a target
/// chosen; its grasping configurations (force-closure ones first, §10) and a certified
/// path to one from the arm's configuration; the path timed; executed on any back end
/// (GraspExecutor.h); a wait; the lift where the back end can. Every stage's output and
/// wall-clock time is in the result, and a stage that stops the operation says why.
///
/// With a frame source (RunRequest::replan) the camera keeps looking while the arm moves:
/// every new frame is detected again (the arm masked at its measured state), and when the
/// target has moved or an obstacle has entered the path still to go, the follower halts
/// (STOP: the arm holds where it is) and a new certified plan starts from the measured
/// state, as the paper's
/// RAMP adapts its path to what it senses. Replanning needs a back end that can halt
/// (GraspExecutor::canReplan: the simulated and the real arm).
///
/// \code
///   cgrasp::RunRequest request{depth, camera, cgrasp::loadArm("octarm"), start};
///   cgrasp::SimulatedArm arm(request.arm, start);
///   cgrasp::SimulatedClock clock;
///   cgrasp::ArmGraspExecutor executor(arm, clock);
///   cgrasp::RunResult result = cgrasp::runGrasp(request, executor);
///   if (result.status == cgrasp::RunStatus::kGrasped) ...
/// \endcode
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cgrasp/hw/GraspExecutor.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "cgrasp/planners/GraspPlanning.h"

namespace cgrasp {

/// How an operation ended (§11's `status`).
enum class RunStatus {
  kGrasped,       ///< the arm reached the grasp (back ends that cannot lift)
  kLifted,        ///< the lift held (physics)
  kNoTable,       ///< no table plane in the frame
  kNoObject,      ///< nothing on the table but the arm
  kNotGraspable,  ///< no free grasping configuration of the target (reason given)
  kNoPath,        ///< no certified path in time
  kAborted,       ///< the arm's watchdog stopped the run (§8's cause given)
  kNotLifted,     ///< reached, but the object did not rise and stay (physics)
};

/// §11's name of a status: "grasped", "no_table", ...
const char* toString(RunStatus status);

/// Which detected object to grasp.
struct TargetChoice {
  enum class Rule { kLargest, kNearest, kId };
  Rule rule = Rule::kLargest;
  std::string id;  ///< with kId
  /// "nearest", "largest" or an object id; throws InputError for an empty string.
  static TargetChoice parse(const std::string& text);
};

/// The camera while the arm moves: frame `index` (1, 2, ...), taken `time` s after the
/// execution began, with the arm measured at `arm`; nullopt when there is no such frame.
using FrameSource = std::function<std::optional<perception::DepthImage>(int index, double time,
                                                                        const Configuration& arm)>;

/// Replanning from new frames.
struct ReplanOptions {
  FrameSource frames;                ///< empty: the first frame is the only one
  double frame_period = 1.0 / 30.0;  ///< s between frames (the Kinect's 30 Hz)
  /// m the target's footprint centroid may move before its grasp is planned again.
  double target_tolerance = 0.01;
  /// m: the detected object nearest the target's last centroid, within this, is the target.
  double target_match = 0.1;
  int max_replans = 20;  ///< more than this many halts ends the run as no_path
  /// s a halted arm holds, planning again on every new frame, while no path is found
  /// (an obstacle passing through); then the run ends as no_path.
  double wait_limit = 5.0;
};

/// One halt and the plan that followed it.
struct ReplanEvent {
  double time = 0.0;             ///< s after the execution began
  double settle = 0.0;           ///< s held after the halt for the arm to come to rest
  int frame = 0;                 ///< the frame that caused it
  std::string cause;             ///< e.g. "object_2 entered the path", "the target moved 31 mm"
  double path_generation = 0.0;  ///< s spent planning (every attempt)
  double waited = 0.0;           ///< s held without a path, looking for one
  bool planned = false;          ///< false: no certified path from where the arm halted
  /// The last attempt updated the problem (obstacles and start changed, the target taken
  /// as planned) rather than building it anew (the target moved beyond the tolerance).
  bool problem_updated = false;
};

/// One stretch of the execution, between the start or a halt and the next halt or the end.
struct ExecutedSegment {
  double start = 0.0;  ///< s after the execution began
  std::vector<Configuration> path;
  Trajectory trajectory;
  FollowReport follow;
};

struct RunRequest {
  RunRequest(perception::DepthImage frame, perception::CameraModel camera_model, Arm arm_model,
             Configuration arm_start)
      : depth(std::move(frame)),
        camera(std::move(camera_model)),
        arm(std::move(arm_model)),
        start(std::move(arm_start)) {}

  perception::DepthImage depth;  ///< metres along the optical axis, 0 = no reading
  perception::CameraModel camera;
  Arm arm;
  Configuration start;  ///< the arm's configuration when the frame was taken
  TargetChoice target;  ///< default: the largest footprint
  double wrap = 1.0;    ///< the scene's wrap (§4)
  double squeeze = 0.0;
  /// m every obstacle's outline is grown by before planning: the detector's outline is
  /// the visible footprint, a few millimetres inside the object's real edge.
  double obstacle_margin = 0.01;
  /// m the arm's body is grown by when it is masked out of the frame.
  double arm_mask_margin = 0.01;
  perception::DetectionOptions detection;
  PlanRequest plan;
  double period = 0.01;  ///< s between setpoints
  double ramp = 0.5;     ///< s to reach a rate limit
  double delay = 1.0;    ///< s held at the grasp before the lift (the paper's pause)
  ReplanOptions replan;  ///< frames seen while the arm moves (none by default)
};

/// Table II's rows, seconds.
struct RunTimes {
  double object_detection = 0.0;  ///< masking the arm and detecting
  double grasp_generation = 0.0;  ///< object circles and grasping configurations
  double path_generation = 0.0;   ///< the problem's set-up, planning, simplification, check
  double execution = 0.0;         ///< the trajectory's duration
  double delay = 0.0;
  double lift = 0.0;
};

struct RunResult {
  RunStatus status = RunStatus::kNoTable;
  std::string reason;  ///< why, for every status but grasped and lifted; one line
  int masked_pixels = 0;
  perception::DetectionResult detection;
  std::vector<SceneObject> objects;  ///< as detected (the target not grown)
  std::string target;                ///< its id, once chosen
  std::optional<Scene> scene;        ///< what was planned in (obstacles grown)
  PlanResult plan;
  Trajectory trajectory;
  ExecutionReport execution;  ///< with replanning: setpoints and errors over every segment
  RunTimes times;             ///< the first plan's; replans report their own
  std::vector<ReplanEvent> replans;
  /// What was driven: one segment without replanning, one more after every halt.
  std::vector<ExecutedSegment> segments;
  int frames_seen = 0;  ///< new frames detected while the arm moved
  /// s the follower's monitor spent on one new frame (reading, masking, detecting, the
  /// rest of the path checked), at most and in all: in real time, ticks wait for it.
  double frame_check_max = 0.0;
  double frame_check_total = 0.0;
  bool succeeded() const { return status == RunStatus::kGrasped || status == RunStatus::kLifted; }
};

/// Checks the request's numbers; throws InputError naming the first bad one.
void validateRunRequest(const RunRequest& request);

/// Runs the operation. Nothing reaches `executor` unless the plan is certified (the
/// path is re-verified and the trajectory checked against the arm's ranges and rates).
/// Throws InputError for bad input; every other outcome is a status.
RunResult runGrasp(const RunRequest& request, GraspExecutor& executor);

/// The outline grown by `margin` (m): the convex hull of the outline's vertices moved
/// out along 16 directions each, which contains the true offset outline.
std::vector<Eigen::Vector2d> grownOutline(const std::vector<Eigen::Vector2d>& outline,
                                          double margin);

}  // namespace cgrasp
