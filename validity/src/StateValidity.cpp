#include "cgrasp/validity/StateValidity.h"

#include <ompl/base/SpaceInformation.h>

#include <stdexcept>

namespace cgrasp {

namespace ob = ompl::base;

ContinuumValidityChecker::ContinuumValidityChecker(const ob::SpaceInformationPtr& si,
                                                   CollisionCheckerPtr checker)
    : ob::StateValidityChecker(si),
      space_(dynamic_cast<const ContinuumStateSpace*>(si->getStateSpace().get())),
      checker_(std::move(checker)) {
  if (space_ == nullptr) {
    throw std::invalid_argument("ContinuumValidityChecker needs a ContinuumStateSpace");
  }
  if (!checker_) throw std::invalid_argument("ContinuumValidityChecker needs a checker");
  if (space_->sectionCount() != checker_->scene().arm.sectionCount()) {
    throw std::invalid_argument("ContinuumValidityChecker: state space and scene arms differ");
  }
  specs_.clearanceComputationType = checker_->name() == "exact"
                                        ? ob::StateValidityCheckerSpecs::EXACT
                                        : ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
}

bool ContinuumValidityChecker::isValid(const ob::State* state) const {
  return checker_->isValid(space_->configuration(state));
}

bool ContinuumValidityChecker::isValid(const ob::State* state, double& dist) const {
  const Configuration q = space_->configuration(state);
  dist = checker_->margins(q).min();
  return checker_->withinLimits(q) && !checker_->collides(q);
}

double ContinuumValidityChecker::clearance(const ob::State* state) const {
  return checker_->margins(space_->configuration(state)).min();
}

}  // namespace cgrasp
