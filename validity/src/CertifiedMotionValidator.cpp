#include "cgrasp/validity/CertifiedMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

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
  const Scene& scene = checker_->scene();
  target_index_ = scene.targetIndex();
  if (target_index_ >= 0) {
    const SceneObject& target = scene.objects[static_cast<size_t>(target_index_)];
    target_outline_ = target.outline();
    if (target_outline_.empty()) {
      target_center_ = target.center;
      target_radius_ = target.radius;
    }
    const int n = scene.arm.sectionCount();
    distal_need_ = scene.arm.section(n - 1).radius - scene.squeeze;
  }
}

CertifiedMotionValidator::TargetClearance CertifiedMotionValidator::targetWithin(
    const Eigen::Vector2d& center, double radius) const {
  // The outline within the disk shrunk by the tube's need keeps the tube's target margin
  // >= -excess outside the disk (the distance to the outline is at least |p - c| less the
  // outline's reach from c). An excess up to f / 2 absorbs the rounding of a grasp that
  // lies on the circle exactly.
  const double reach = radius - distal_need_;
  if (!(reach > 0.0)) return TargetClearance::None;
  double excess = -reach;
  if (target_outline_.empty()) {
    excess = (target_center_ - center).norm() + target_radius_ - reach;
  } else {
    for (const Eigen::Vector2d& v : target_outline_)
      excess = std::max(excess, (v - center).norm() - reach);
  }
  if (excess <= 0.0) return TargetClearance::Strict;
  return excess <= 0.5 * options_.target_forgiveness ? TargetClearance::Forgiven
                                                     : TargetClearance::None;
}

CertifiedMotionValidator::TargetClearance CertifiedMotionValidator::wrapClearance(
    const Configuration& a, const Configuration& b) const {
  if (target_index_ < 0) return TargetClearance::None;
  const int n = a.sections();
  if (!((a.phi.array() == 0.0).all() && (b.phi.array() == 0.0).all())) {
    return TargetClearance::None;
  }
  for (int i = 0; i + 1 < n; ++i) {
    if (a.kappa[i] != b.kappa[i] || a.length[i] != b.length[i]) return TargetClearance::None;
  }
  PlanarPose tips[kMaxSections + 1];
  planarTips(a, tips);
  const PlanarPose& base = tips[n - 1];
  // The end curled furthest to each side bounds every intermediate arc on that side.
  TargetClearance best = TargetClearance::None;
  const double k_pos = std::max(a.kappa[n - 1], b.kappa[n - 1]);
  const double k_neg = std::min(a.kappa[n - 1], b.kappa[n - 1]);
  if (k_pos > 0.0) {
    const SectionCircle circle = sectionCircle(base, k_pos);
    best = std::max(best, targetWithin(circle.center, circle.radius()));
  }
  if (k_neg < 0.0) {
    const SectionCircle circle = sectionCircle(base, k_neg);
    best = std::max(best, targetWithin(circle.center, circle.radius()));
  }
  return best;
}

bool CertifiedMotionValidator::recentlyCertified(const Configuration& a,
                                                 const Configuration& b) const {
  // The caller holds count_mutex_.
  for (std::size_t k = 0; k < recent_count_; ++k) {
    const RecentMotion& m = recent_[(recent_next_ + kRecentMotions - 1 - k) % kRecentMotions];
    if (sameConfiguration(m.b, b) && sameConfiguration(m.a, a)) return true;
  }
  return false;
}

void CertifiedMotionValidator::rememberCertified(const Configuration& a,
                                                 const Configuration& b) const {
  std::lock_guard<std::mutex> lock(count_mutex_);
  recent_[recent_next_] = {a, b};
  recent_next_ = (recent_next_ + 1) % kRecentMotions;
  recent_count_ = std::min(recent_count_ + 1, kRecentMotions);
}

MotionCertificate CertifiedMotionValidator::certify(const Configuration& a,
                                                    const Configuration& b) const {
  MotionCertificate cert;
  {
    std::lock_guard<std::mutex> lock(count_mutex_);
    if (recentlyCertified(a, b)) {
      cert.valid = true;  // with no checks made this time
      cert.last_valid = 1.0;
      return cert;
    }
  }
  // The end first: most invalid motions end in an invalid state (OMPL does the same).
  if (!checker_->isValid(b)) {
    cert.checks = 1;
    return cert;
  }
  cert = certifyChecked(a, b, wrapClearance(a, b), 1);
  if (cert.valid) rememberCertified(a, b);
  return cert;
}

MotionCertificate CertifiedMotionValidator::certifyChecked(const Configuration& a,
                                                           const Configuration& b,
                                                           TargetClearance clearance,
                                                           int checks_made) const {
  MotionCertificate cert;
  cert.checks = checks_made;
  const CollisionChecker& checker = *checker_;
  if (!checker.withinLimits(a)) return cert;
  // A wrapping motion keeps the distal section off the target (file comment) and moves no
  // other section: the target is not looked at (a cap of -inf skips it).
  const bool wrap = clearance != TargetClearance::None;
  const double no_target = -std::numeric_limits<double>::infinity();
  auto accept = [&cert] {
    cert.valid = true;
    cert.last_valid = 1.0;
    return cert;
  };
  const double f = options_.target_forgiveness;
  double t = 0.0, prev_t = 0.0, prev_c = 0.0;
  // An upper bound on the next state's c, once a step's c was exact (file comment).
  double next_c_bound = std::numeric_limits<double>::infinity();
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
    // No component matters above c's bound either.
    const double enough = std::min(std::max(rest, options_.min_margin), next_c_bound);
    double target_cap = std::max(0.0, enough - f);
    while (target_cap + f < enough) target_cap = std::nextafter(target_cap, enough);  // rounding
    Margins m =
        checker.cappedMargins(q, Margins{enough, wrap ? no_target : target_cap, 2.0 * enough});
    ++cert.checks;
    // Clear of the target by the wrap argument; strictly so unless within the slack.
    if (wrap) m.target = clearance == TargetClearance::Strict ? enough : no_target;
    if (m.objects >= -kContactTolerance && m.target >= -kContactTolerance &&
        m.self >= -kContactTolerance) {
      cert.last_valid = t;
    }
    const double c = std::min({m.objects, wrap ? enough : m.target + f, 0.5 * m.self});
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
          if (provedInvalid(p, wrap)) return cert;
        }
      }
    }
    prev_t = t;
    prev_c = c;
    // Below its cap, the binding component was exact, and over the step (backbone motion
    // at most c) each part of c grows by at most c.
    next_c_bound = c < enough ? 2.0 * c : std::numeric_limits<double>::infinity();
    t += dt;
    if (t >= 1.0) return accept();
  }
  return cert;
}

void CertifiedMotionValidator::count(bool valid) const {
  // OMPL's counters are plain integers; concurrent planners must not race on them.
  std::lock_guard<std::mutex> lock(count_mutex_);
  countLocked(valid);
}

void CertifiedMotionValidator::countLocked(bool valid) const {
  if (valid) {
    ++valid_;
  } else {
    ++invalid_;
  }
}

bool CertifiedMotionValidator::provedInvalid(const Configuration& q, bool wrap) const {
  // Sign questions only: a cap of 0 (or -f for the target) answers them exactly.
  const double f = options_.target_forgiveness;
  const double no_target = -std::numeric_limits<double>::infinity();
  const Margins m = checker_->cappedMargins(q, Margins{0.0, wrap ? no_target : -f, 0.0});
  return m.objects < 0.0 || (!wrap && m.target < -f) || m.self < 0.0;
}

bool CertifiedMotionValidator::rejectQuickly(const Configuration& a, const Configuration& b,
                                             bool wrap) const {
  // Evenly spaced states at most 2 cm of backbone motion apart (a power of two of them, up
  // to 16): any invalid one proves the motion invalid for the price of a validity check,
  // where certification would step through margins up to the contact. Visited by
  // bisection, midpoint first, as collisions sit inside motions, not at their ends.
  const double total = displacementBound(a, b);
  int samples = 1;
  while (samples < 16 && samples * 0.02 < total) samples *= 2;
  for (int stride = samples / 2; stride >= 1; stride /= 2) {
    for (int k = stride; k < samples; k += 2 * stride) {
      const Configuration q = interpolate(a, b, static_cast<double>(k) / samples);
      // Between checked states certification forgives the target up to f: a sample that
      // presses it less must not reject what the other overload accepts. One sign query
      // answers it (a sample between two in-range ends is in range: the limits are convex).
      if (!checker_->withinLimits(q) || provedInvalid(q, wrap)) return true;
    }
  }
  return false;
}

bool CertifiedMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const Configuration a = space_->configuration(s1), b = space_->configuration(s2);
  {
    std::lock_guard<std::mutex> lock(count_mutex_);
    if (recentlyCertified(a, b)) {
      countLocked(true);
      return true;
    }
  }
  if (!checker_->isValid(b)) {
    count(false);
    return false;
  }
  // One wrap test serves the quick rejection and the certification.
  const TargetClearance clearance = wrapClearance(a, b);
  if (rejectQuickly(a, b, clearance != TargetClearance::None)) {
    count(false);
    return false;
  }
  // The end's check counts as in certify(): both overloads have one budget, so a
  // remembered certificate is the one either would compute.
  const MotionCertificate cert = certifyChecked(a, b, clearance, 1);
  count(cert.valid);
  if (cert.valid) rememberCertified(a, b);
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
