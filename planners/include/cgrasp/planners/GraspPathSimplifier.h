/// \file GraspPathSimplifier.h
/// Shortens a path to a grasp without leaving what makes it a solution: every new motion
/// is checked by the space information's (certified) motion validator, the start stays
/// exactly the start, and the path still ends exactly on a stored grasping configuration.
///
/// Steps: (1) greedy vertex reduction, connecting each waypoint to the farthest later
/// one it reaches; (2) retargeting, replacing the tail by a straight motion to another
/// goal configuration when that is shorter (the goal is a set, the planner only found
/// one of its members; a lazy GraspGoal's slots are evaluated only when they would
/// shorten it); (3) pulling each interior waypoint part of the way (1/2, else 1/4)
/// towards the midpoint of its neighbours while its motions stay valid, which never
/// lengthens the path and shrinks detours through far waypoints (a pre-grasp, a via);
/// (4) OMPL's random shortcutting (PathSimplifier::shortcutPath) with a bounded number
/// of attempts; then (1) again.
#pragma once

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

namespace cgrasp {

struct SimplifyOptions {
  unsigned int shortcut_attempts = 100;  ///< OMPL shortcutPath's maxSteps
  /// Nearest goal configurations tried per waypoint; of a lazy GraspGoal, a slot's first
  /// evaluation counts as a try whether or not its member is then worth a motion.
  unsigned int retarget_goals = 32;
  unsigned int pull_rounds = 3;  ///< passes pulling waypoints towards their neighbours' midpoint
};

/// What simplification did (lengths in the state space's metric).
struct SimplifyReport {
  double length_before = 0.0;
  double length_after = 0.0;
  bool retargeted = false;
};

/// Simplifies `path` in place; `goal` supplies the configurations a retargeted path may
/// end on (null: no retargeting).
SimplifyReport simplifyGraspPath(ompl::geometric::PathGeometric& path,
                                 const ompl::base::GoalSampleableRegion* goal,
                                 const SimplifyOptions& options = {});

}  // namespace cgrasp
