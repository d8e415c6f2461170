#include "cgrasp/validity/CertifiedMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cgrasp/kinematics/MotionBounds.h"

namespace cgrasp {

namespace ob = ompl::base;

CertifiedMotionValidator::CertifiedMotionValidator(const ob::SpaceInformationPtr& si,
                                                   CollisionCheckerPtr checker,
                                                   CertifiedMotionOptions options)
    : ob::MotionValidator(si),
      space_(dynamic_cast<const ContinuumStateSpace*>(si->getStateSpace().get())),
      checker_(std::move(checker)),
      options_(options) {
  if (space_ == nullptr) {
    throw std::invalid_argument("CertifiedMotionValidator needs a ContinuumStateSpace");
  }
  if (!checker_) throw std::invalid_argument("CertifiedMotionValidator needs a checker");
  if (!(options_.target_forgiveness >= 0.0) || !(options_.min_margin > 0.0) ||
      options_.max_checks < 1) {
    throw std::invalid_argument("CertifiedMotionValidator: invalid options");
  }
}

MotionCertificate CertifiedMotionValidator::certify(const Configuration& a,
                                                    const Configuration& b) const {
  MotionCertificate cert;
  const CollisionChecker& checker = *checker_;
  // The end first: most invalid motions end in an invalid state (OMPL does the same).
  cert.checks = 1;
  if (!checker.isValid(b)) return cert;
  if (!checker.withinLimits(a)) return cert;
  const double total = displacementBound(a, b);
  if (!(total > 0.0)) {
    cert.valid = true;
    cert.last_valid = 1.0;
    return cert;
  }
  const double f = options_.target_forgiveness;
  double t = 0.0;
  while (cert.checks < options_.max_checks) {
    const Configuration q = interpolate(a, b, t);
    const Margins m = checker.margins(q);
    ++cert.checks;
    if (m.objects >= -kContactTolerance && m.target >= -kContactTolerance &&
        m.self >= -kContactTolerance) {
      cert.last_valid = t;
    }
    const double c = std::min({m.objects, m.target + f, 0.5 * m.self});
    if (!(c >= options_.min_margin)) return cert;
    // The rest of the motion, q(t) -> b, is itself a linear interpolation whose bound is
    // at most (1 - t) times the whole one (its endpoint values are dominated), and it
    // scales linearly in its own parameter: the step may use it instead of `total`.
    const double rest = displacementBound(q, b);
    if (!(rest > 0.0) || c >= rest) {
      cert.valid = true;
      cert.last_valid = 1.0;
      return cert;
    }
    t += (1.0 - t) * c / rest;
    if (t >= 1.0) {
      cert.valid = true;
      cert.last_valid = 1.0;
      return cert;
    }
  }
  return cert;
}

void CertifiedMotionValidator::count(bool valid) const {
  // OMPL's counters are plain integers; concurrent planners must not race on them.
  std::lock_guard<std::mutex> lock(count_mutex_);
  if (valid) {
    ++valid_;
  } else {
    ++invalid_;
  }
}

bool CertifiedMotionValidator::rejectQuickly(const Configuration& a, const Configuration& b) const {
  // Evenly spaced states a few centimetres of backbone motion apart: any invalid one
  // proves the motion invalid for the price of a validity check, where certification
  // would step through margins up to the contact.
  const double total = displacementBound(a, b);
  const int samples = std::min(16, static_cast<int>(std::ceil(total / 0.02)));
  for (int k = 1; k < samples; ++k) {
    if (!checker_->isValid(interpolate(a, b, static_cast<double>(k) / samples))) return true;
  }
  return false;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const Configuration a = space_->configuration(s1), b = space_->configuration(s2);
  if (!checker_->isValid(b) || rejectQuickly(a, b)) {
    count(false);
    return false;
  }
  const MotionCertificate cert = certify(a, b);
  count(cert.valid);
  return cert.valid;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                           std::pair<ob::State*, double>& last_valid) const {
  const MotionCertificate cert = certify(space_->configuration(s1), space_->configuration(s2));
  count(cert.valid);
  if (!cert.valid) {
    last_valid.second = cert.last_valid;
    if (last_valid.first != nullptr) {
      space_->interpolate(s1, s2, cert.last_valid, last_valid.first);
    }
  }
  return cert.valid;
}

}  // namespace cgrasp
