/// \file GraspProblem.h
/// A scene turned into an OMPL planning problem, as the paper's pipeline does it
/// (Secs. II-V): the target's object circles, grown to the arm's surface; every
/// grasping configuration on them; those that the scene leaves free as the goal; the
/// continuum state space, a collision checker and the certified motion validator.
/// The goal rates free grasps against the target (force closure and quality,
/// ForceClosure.h, with the target's friction and the scene's squeeze) and by default
/// prefers the force-closure ones (GraspGoal::Options::prefer_force_closure).
///
/// Set-up pays only for what the planner uses: the goal is lazy (GraspGoal.h), so a grasp
/// is collision-checked and rated the first time a planner or a verification asks for it,
/// and "every grasp is blocked" is established only when a plan fails (feasible(),
/// reason()). The checker, state space and OMPL objects are built once.
///
/// Replanning at camera rate: update() takes the scene of the next frame (objects moved,
/// a new start) and changes only what depends on what changed. Moving obstacles or the
/// start keeps the grasp sets, the goal's slots and ratings, and every admission verdict
/// of a grasp far from whatever moved; only a changed target (or arm, wrap, squeeze)
/// rebuilds the problem. The result is exactly the problem a fresh GraspProblem would
/// build from the new scene. planGrasp with PlanRequest::previous then re-certifies the
/// previous path from the new start and returns it at once when it still holds:
///
/// \code
///   cgrasp::GraspProblem problem(scene);              // once
///   cgrasp::PlanResult plan = cgrasp::planGrasp(problem, {});
///   for (;;) {                                        // every camera frame
///     scene = nextFrame();                            // objects moved, the arm's start
///     problem.update(scene);
///     cgrasp::PlanRequest request;
///     request.previous = plan.path;                   // reused when still certified
///     plan = cgrasp::planGrasp(problem, request);     // plan.reused says which
///   }
/// \endcode
///
/// Everything it builds is plain OMPL: take the SimpleSetup and use any planner, or take
/// the state space, validity checker, motion validator or goal into your own set-up.
#pragma once

#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <string>
#include <vector>

#include "cgrasp/goals/ForceClosure.h"
#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/goals/GraspGoal.h"
#include "cgrasp/goals/TangentPairs.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"
#include "cgrasp/validity/CertifiedMotionValidator.h"
#include "cgrasp/validity/CollisionChecker.h"
#include "cgrasp/validity/CountingChecker.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

/// Which collision checker validates states.
enum class CheckerKind {
  Exact,  ///< the exact planar checker (planar arms; the fast path)
  Fcl,    ///< FCL capsule chains
};

struct GraspProblemOptions {
  CheckerKind checker = CheckerKind::Exact;
  double capsule_excess = 1e-3;  ///< FCL capsules' largest excess over the tube, m
  GraspOptions grasp;            ///< wrap is taken from the scene
  /// How many goal configurations, seed, threshold, and prefer_force_closure (the
  /// goal's `admit` and `rate` are set by GraspProblem).
  GraspGoal::Options goal;
  ForceClosureOptions force_closure;  ///< how grasps are rated
  /// Uniform draws per rejected goal configuration when topping up a family whose
  /// spread-out configurations collide (GraspGoal::Options::oversample).
  unsigned int candidates_per_family = 16;
  /// Count every collision query (see counter()); benchmarks report it.
  bool count_checks = false;
};

/// Wall-clock seconds of each step, as the paper's Table II reports them.
struct GraspTimings {
  double object_circles = 0.0;
  double grasping_configurations = 0.0;
  double problem_setup = 0.0;
  double update = 0.0;  ///< the last update(), seconds
};

/// What GraspProblem::update changed.
struct GraspProblemUpdate {
  bool rebuilt = false;                      ///< target, arm, wrap or squeeze changed: built anew
  bool start_changed = false;                ///< the start configuration changed
  std::vector<std::string> changed_objects;  ///< ids of objects moved, added or removed
};

/// The grasp circles of a target (CONVENTIONS.md §6): its minimum enclosing circle and
/// the appendix's tangent pairs, every circle grown by `offset` (tube radius of section 3
/// less squeeze; one offset keeps a tangent pair tangent).
struct GraspCircles {
  ObjectCircle enclosing;
  std::vector<TangentPair> pairs;
};
GraspCircles graspCircles(const SceneObject& target, double offset);

class GraspProblem {
 public:
  /// Builds everything; throws InputError for an invalid scene. An infeasible scene is
  /// not an error: check feasible() and reason().
  explicit GraspProblem(Scene scene, const GraspProblemOptions& options = {});

  const Scene& scene() const { return scene_; }
  const GraspCircles& circles() const { return circles_; }
  /// Solved grasp sets: cases 1-6 on the enclosing circle, then 7-10 per tangent pair.
  const std::vector<GraspSet>& graspSets() const { return sets_; }
  /// Cases with at least one grasping configuration that the scene leaves free.
  std::vector<int> freeCases() const;
  /// Grasping configurations found feasible by the analysis (before collision checking).
  size_t analyticCount() const { return analytic_count_; }

  /// True when some grasping configuration is free in the scene and the start is valid
  /// (evaluates the lazy goal until one free grasp is found).
  bool feasible() const;
  /// True when the start configuration is valid in the scene.
  bool startValid() const { return start_valid_; }
  /// Why not, when infeasible (empty otherwise). When every grasp is blocked it says what
  /// the goal's spread configurations hit, most often first.
  const std::string& reason() const;

  /// The next frame's scene: moved, added or removed objects and a new start are taken
  /// in place, keeping what still holds (see the file comment); a changed target, arm,
  /// wrap or squeeze rebuilds. Throws InputError for an invalid scene (the problem is
  /// then unchanged). Not thread-safe: call it between plans.
  GraspProblemUpdate update(Scene scene);
  /// update() with only the start changed.
  void setStart(const Configuration& start);
  /// update() with object `id` replaced by `moved` (same id). InputError if no such id.
  GraspProblemUpdate moveObject(const std::string& id, const SceneObject& moved);

  const ContinuumStateSpacePtr& space() const { return space_; }
  const CollisionCheckerPtr& checker() const { return checker_; }
  /// The query counter when GraspProblemOptions::count_checks, else null.
  const CountingChecker* counter() const { return counter_.get(); }
  /// The goal (null when no case is feasible for the target; lazy, see GraspGoal.h).
  const std::shared_ptr<GraspGoal>& goal() const { return goal_; }
  /// A SimpleSetup with space, validity checker, certified motion validator, start and
  /// goal set; the planner is the caller's choice.
  const ompl::geometric::SimpleSetupPtr& simpleSetup() const { return setup_; }
  const GraspTimings& timings() const { return timings_; }

 private:
  void installChecker();
  void installStart();
  GraspGoal::Options goalOptions() const;
  /// What the goal's spread configurations hit, as " (...)", for the blocked reason.
  std::string blockingSummary() const;
  Scene scene_;
  GraspProblemOptions options_;
  GraspCircles circles_;
  std::vector<GraspSet> sets_;
  size_t analytic_count_ = 0;
  ContinuumStateSpacePtr space_;
  CollisionCheckerPtr checker_;
  std::shared_ptr<CountingChecker> counter_;
  std::shared_ptr<GraspGoal> goal_;
  ompl::geometric::SimpleSetupPtr setup_;
  bool start_valid_ = false;
  std::string start_reason_;     ///< why the start is invalid, when it is
  std::string analytic_reason_;  ///< why no case is feasible, when none is
  mutable std::string reason_;
  GraspTimings timings_;
};

}  // namespace cgrasp
