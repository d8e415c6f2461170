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
  return certify(a, b, false);
}

MotionCertificate CertifiedMotionValidator::certify(const Configuration& a, const Configuration& b,
                                                    bool end_checked) const {
  MotionCertificate cert;
  const CollisionChecker& checker = *checker_;
  // The end first: most invalid motions end in an invalid state (OMPL does the same).
  if (!end_checked) {
    cert.checks = 1;
    if (!checker.isValid(b)) return cert;
  }
  if (!checker.withinLimits(a)) return cert;
  auto accept = [&cert] {
    cert.valid = true;
    cert.last_valid = 1.0;
    return cert;
  };
  const double f = options_.target_forgiveness;
  // A state ahead is proved invalid when an object or self margin is negative or the target
  // is pressed deeper than the forgiveness: no certificate can pass it.
  const Margins sign_caps{0.0, -f, 0.0};
  double t = 0.0, prev_t = 0.0, prev_c = 0.0;
  while (cert.checks < options_.max_checks) {
    const Configuration q = interpolate(a, b, t);
    // The rest of the motion, q(t) -> b, is itself a linear interpolation whose bound is
    // at most (1 - t) times the whole one (its endpoint values are dominated), and it
    // scales linearly in its own parameter: the step uses it rather than the whole one.
    const double rest = displacementBound(q, b);
    if (!(rest > 0.0)) return accept();  // q(t) is b, which is valid
    // Margins at or above these caps certify the whole rest at once (c >= rest below):
    // the checker need not compute them exactly. The caps are at least min_margin too, so
    // that the test against it reads the same as on uncapped margins.
    const double enough = std::max(rest, options_.min_margin);
    double target_cap = std::max(0.0, enough - f);
    while (target_cap + f < enough) target_cap = std::nextafter(target_cap, enough);  // rounding
    const Margins m = checker.cappedMargins(q, Margins{enough, target_cap, 2.0 * enough});
    ++cert.checks;
    if (m.objects >= -kContactTolerance && m.target >= -kContactTolerance &&
        m.self >= -kContactTolerance) {
      cert.last_valid = t;
    }
    const double c = std::min({m.objects, m.target + f, 0.5 * m.self});
    if (!(c >= options_.min_margin)) return cert;
    if (c >= rest) return accept();
    const double dt = (1.0 - t) * c / rest;
    // Approaching a contact, the certified steps shrink geometrically (each one by the
    // ratio of the true closing speed to the bound). One boolean check where the last two
    // margins extrapolate to below zero usually finds the contact for a fraction of the
    // price of the margins down to min_margin; a miss costs one cheap check.
    if (t > 0.0 && c < prev_c && cert.checks + 2 <= options_.max_checks) {
      const double ahead = t + 1.5 * c * (t - prev_t) / (prev_c - c);
      if (ahead > t + dt && ahead < 1.0) {
        const Configuration p = interpolate(a, b, ahead);
        ++cert.checks;
        if (checker.collides(p)) {
          ++cert.checks;
          const Margins mp = checker.cappedMargins(p, sign_caps);
          if (mp.objects < 0.0 || mp.target < -f || mp.self < 0.0) return cert;
        }
      }
    }
    prev_t = t;
    prev_c = c;
    t += dt;
    if (t >= 1.0) return accept();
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
  // Evenly spaced states at most 2 cm of backbone motion apart (a power of two of them, up
  // to 16): any invalid one proves the motion invalid for the price of a validity check,
  // where certification would step through margins up to the contact. Visited by
  // bisection, midpoint first, as collisions sit inside motions, not at their ends.
  const double total = displacementBound(a, b);
  int samples = 1;
  while (samples < 16 && samples * 0.02 < total) samples *= 2;
  for (int stride = samples / 2; stride >= 1; stride /= 2) {
    for (int k = stride; k < samples; k += 2 * stride) {
      if (!checker_->isValid(interpolate(a, b, static_cast<double>(k) / samples))) return true;
    }
  }
  return false;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const Configuration a = space_->configuration(s1), b = space_->configuration(s2);
  if (!checker_->isValid(b) || rejectQuickly(a, b)) {
    count(false);
    return false;
  }
  const MotionCertificate cert = certify(a, b, true);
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
