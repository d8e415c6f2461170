/// \file GraspPlanning.h
/// The whole planning step in one call: plan on a GraspProblem with a planner chosen by
/// name, simplify the path while keeping it certified, verify it, and report it with the
/// grasp it reaches and the time each step took (the paper's Table II).
///
/// \code
///   cgrasp::GraspProblem problem(cgrasp::loadScene("data/scenes/demo.yaml"));
///   cgrasp::PlanResult result = cgrasp::planGrasp(problem, {});
///   if (result.status == cgrasp::PlanStatus::Exact) use(result.path);
/// \endcode
#pragma once

#include <string>
#include <vector>

#include "cgrasp/planners/GraspPathSimplifier.h"
#include "cgrasp/planners/GraspProblem.h"
#include "cgrasp/planners/PlannerRegistry.h"

namespace cgrasp {

enum class PlanStatus {
  Exact,       ///< a verified path to a grasping configuration
  Infeasible,  ///< no free grasping configuration, or the start is invalid
  Failed,      ///< the planner found no exact path in time
};
const char* toString(PlanStatus status);

struct PlanRequest {
  std::string planner = "GraspConnect";
  PlannerParameters parameters;
  double time = 1.0;  ///< planning time limit, seconds
  bool simplify = true;
  SimplifyOptions simplification;
  /// A previous plan's path (e.g. the last frame's, after GraspProblem::update). When not
  /// empty, the path with its first waypoint replaced by the problem's start is
  /// re-certified first and, when it still holds (every motion certified, the end still a
  /// goal grasp), returned at once without planning (PlanResult::reused).
  std::vector<Configuration> previous;
};

struct PlanTimings {
  double planning = 0.0;  ///< planner's solve, incl. its set-up (or the reuse check)
  double simplification = 0.0;
  double verification = 0.0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Failed;
  std::string planner;
  std::string reason;  ///< why not Exact
  std::vector<Configuration> path;
  int grasp_case = 0;
  /// The object circles of the grasp reached (one, or cir1 and cir2).
  std::vector<ObjectCircle> circles;
  /// The grasp reached, rated against the target (ForceClosure.h; quality 0 unless
  /// force closure).
  bool force_closure = false;
  double quality = 0.0;
  double length = 0.0;  ///< path length in the state space's metric
  /// Where the planner itself started and ended, before the ends were snapped to the
  /// scene's start and the stored grasping configuration; `path` is what was verified.
  Configuration planner_start, planner_end;
  /// Largest change of any variable that the snap made (rounding of the state space's
  /// scaled coordinates: at most kMaxEndSnap).
  double end_snap = 0.0;
  /// True when `path` is PlanRequest::previous re-certified from the new start.
  bool reused = false;
  PlanTimings timings;
};

/// The largest snap of a path's ends that planGrasp accepts (1/m or m): rounding only.
constexpr double kMaxEndSnap = 1e-9;

/// Plans, simplifies, snaps the ends to the exact start and stored grasping configuration,
/// and verifies the path it returns (every segment re-certified by the motion validator).
/// Throws InputError for an unknown planner or parameter.
PlanResult planGrasp(GraspProblem& problem, const PlanRequest& request);

/// True when every segment of `path` is certified valid by the problem's motion
/// validator and the path ends on one of its goal configurations.
bool verifyGraspPath(const GraspProblem& problem, const std::vector<Configuration>& path);

}  // namespace cgrasp
