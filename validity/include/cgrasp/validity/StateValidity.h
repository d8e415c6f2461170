/// \file StateValidity.h
/// OMPL state validity for a continuum arm: a state is valid when its configuration is
/// within the arm's limits and touches nothing it must not (CollisionChecker.h).
#pragma once

#include <ompl/base/StateValidityChecker.h>

#include "cgrasp/state_spaces/ContinuumStateSpace.h"
#include "cgrasp/validity/CollisionChecker.h"

namespace cgrasp {

/// StateValidityChecker over a ContinuumStateSpace, built on either collision checker.
/// clearance() is the checker's margin: the signed distance in metres from the tubes to
/// the nearest thing they must not touch (objects, the target less its squeeze, the other
/// non-adjacent sections); 0 at contact, negative when in collision. Thread-safe.
class ContinuumValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// `si` must use a ContinuumStateSpace for the checker's arm.
  ContinuumValidityChecker(const ompl::base::SpaceInformationPtr& si, CollisionCheckerPtr checker);

  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;

  const CollisionChecker& checker() const { return *checker_; }
  const CollisionCheckerPtr& checkerPtr() const { return checker_; }
  const ContinuumStateSpace& space() const { return *space_; }

 private:
  const ContinuumStateSpace* space_;
  CollisionCheckerPtr checker_;
};

}  // namespace cgrasp
