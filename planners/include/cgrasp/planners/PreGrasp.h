/// \file PreGrasp.h
/// Pre-grasps and tucks: the configurations through which cgrasp's planners approach a
/// grasp. Every grasp lays the distal section on an object circle (CONVENTIONS.md §4); a
/// pre-grasp differs from its grasp in the distal section alone, so the motion from it to
/// the grasp (the wrap) curls and extends that section only, which the certified motion
/// validator proves clear of the target in closed form (CertifiedMotionValidator.h,
/// "Wrapping motions"). A tuck is a configuration with the distal section of a pre-grasp
/// and the proximal sections of another configuration: curl the distal section in where
/// the arm is, then carry it to the grasp.
#pragma once

#include <ompl/base/State.h>

#include "cgrasp/state_spaces/ContinuumStateSpace.h"

namespace cgrasp {

/// How a pre-grasp differs from its grasp: the distal curvature scaled by `curl`, the
/// distal length moved by the fraction `retract` towards the shortest.
struct PreGraspShape {
  double curl;
  double retract;
};
/// The approach pre-grasp: shortest, a quarter of the grasp's curvature.
constexpr PreGraspShape kApproachPreGrasp{0.25, 1.0};
/// The tucked pre-grasp: shortest, half the grasp's curvature (compact enough to be
/// carried past obstacles a sweeping distal section would hit).
constexpr PreGraspShape kTuckedPreGrasp{0.5, 1.0};

/// Writes to `out` the grasp with its distal curvature scaled by `curl` and its distal
/// length moved by the fraction `retract` towards the shortest, clamped to the ranges.
/// Returns false when that is the grasp itself (no wrap to make).
bool makePreGrasp(const ContinuumStateSpace& space, const ompl::base::State* grasp, double curl,
                  double retract, ompl::base::State* out);

/// Writes to `out` the configuration `proximal` with the distal section of `distal`.
void makeTuck(const ContinuumStateSpace& space, const ompl::base::State* proximal,
              const ompl::base::State* distal, ompl::base::State* out);

}  // namespace cgrasp
