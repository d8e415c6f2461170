/// \file CertifiedMotionValidator.h
/// Motion checking that cannot miss a collision along the linearly interpolated motion
/// (CONVENTIONS.md §2), however thin the obstacle or fast the sweep: conservative
/// advancement (Mirtich, "Impulse-based dynamic simulation of rigid body systems", 1996)
/// applied to a motion in configuration space, in the form of exact motion validation of
/// Schwarzer, Saha and Latombe, "Adaptive dynamic collision checking for single and
/// multiple articulated robots in complex environments" (IEEE T-RO 2005): each step is
/// the clearance over a bound on how fast any backbone point can move.
///
/// Argument. Let D = displacementBound(a, b) (MotionBounds.h): every backbone point, followed
/// at a fixed fraction of its section, moves by at most D along a -> b, and by at most
/// (t' - t) D between q(t) and q(t'), because the sub-motion's endpoint curvatures and
/// lengths are dominated by those of a and b. A distance from a section to a fixed object
/// therefore shrinks by at most the displacement, and a distance between two sections by at
/// most twice it. At q(t), with margins m_obj (objects), m_tgt (target with squeeze) and
/// m_self (non-adjacent sections) (lower bounds from the checker), every q(t'') with
///   (t'' - t) D <= c = min(m_obj, m_tgt + f, m_self / 2)
/// keeps m_obj >= 0, m_self >= 0 and m_tgt >= -f. The validator steps t += c / D.
///
/// Termination. The target is touched by design at a grasp (m_tgt = 0 at the goal), so a
/// motion towards it would otherwise take ever smaller steps. Between checked states the
/// tube may press into the target by at most f more than squeeze, f being the forgiveness
/// §6 allows (no more than the capsules' stated excess, 1 mm by default): near the target
/// the step stays at least f / D. Elsewhere, a margin below `min_margin` (1 um) ends the
/// check as invalid, which is conservative; so does exceeding `max_checks`.
/// Limits are convex (box ranges and convex coupled polygons), so endpoints inside the
/// limits keep the whole segment inside. The end state is checked with the strict rules.
///
/// The bound of the remaining motion. Each step uses R = displacementBound(q(t), b) of the
/// rest q(t) -> b (itself a linear interpolation, dominated as above, so R <= (1 - t) D),
/// and steps t += (1 - t) c / R: the rest is traversed at a bound of R / (1 - t) per unit
/// of t. When c >= R the whole rest is certified and the motion is valid.
///
/// Capped margins. A margin only enters the step through c, and c >= R ends the check, so
/// the checker is asked for min(true margin, cap) per component with caps E (objects),
/// max(0, E - f) (target, rounded up so that cap + f >= E) and 2 E (self), where
/// E = max(R, min_margin) (CollisionChecker::cappedMargins). A component at or above its
/// cap may be reported as any value >= the cap, which still gives c >= R and c >=
/// min_margin; one below its cap is exact, so whenever c < E it is the uncapped c. Caps are
/// >= 0, so the strict-validity test of a state (each component >= -1e-9) reads the same.
/// After a step whose c was below E (so exact), the step moved the backbone by at most c,
/// so each part of c (m_obj, m_tgt + f, m_self / 2) grew by at most c: the next c is at
/// most 2 c, and E is lowered to that bound for the next query, by the same argument.
/// The steps and verdicts are therefore those of the uncapped certification; only
/// distances that cannot matter are skipped (objects and section pairs whose boxes are
/// already further apart than the cap, polygon edges beyond it).
///
/// Look-ahead. Approaching a contact, the steps shrink geometrically (by the ratio of the
/// true closing speed to the bound each time) down to `min_margin`. Where the last two
/// margins extrapolate linearly to zero (1.5 times as far, before b and beyond the next
/// step), one state is tested with `collides` and, if it collides, classified with margins
/// capped at 0, -f and 0: an object or self margin below 0, or a target press deeper than
/// f, is a state no certificate can pass (a certified interval keeps m_obj >= 0,
/// m_self >= 0, m_tgt >= -f), so the motion is invalid, as the stepping would have found;
/// the verdict is the same, only reached sooner. last_valid then stays at the last
/// certified state (a smaller, still strictly valid and certified-reachable fraction).
/// Anything else from the look-ahead is ignored: it never lengthens a step.
///
/// Wrapping motions. A motion that changes only the distal section's curvature and length
/// (every other section identical, planar arm) sweeps arcs that all leave the same base
/// point B with the same tangent. Let kappa* be the end curvature curled furthest to one
/// side and C* its circle (through B, radius 1 / |kappa*|). Every intermediate arc lies on
/// a circle through B that contains C* (curvature of the same sign, no larger) or on the
/// other side of the tangent line, so none enters C*'s open disk. When the target's outline
/// lies within C* shrunk by the distal section's tube radius less squeeze (plus at most
/// f / 2), the distal section's target margin is at least -f / 2 along the whole motion;
/// the other sections do not move, so their margins are those of a. The target then
/// drops out of the certification, which steps on the object and self margins only. This
/// is the last motion of a grasp that wraps section 3 onto an object circle
/// (CONVENTIONS.md §4: section 3 lies on a circle in every case): curling in from a less
/// curled pre-grasp costs a few checks instead of a geometric approach to contact.
///
/// `checks` counts every configuration evaluated (the end state, each margins query, each
/// look-ahead test and its classification). The two-argument checkMotion first tests a few
/// evenly spaced states for validity: one invalid state rejects the motion without
/// certification.
#pragma once

#include <ompl/base/MotionValidator.h>

#include <array>
#include <mutex>
#include <vector>

#include "cgrasp/state_spaces/ContinuumStateSpace.h"
#include "cgrasp/validity/CollisionChecker.h"

namespace cgrasp {

struct CertifiedMotionOptions {
  /// Extra press into the target tolerated between checked states (metres, <= excess).
  double target_forgiveness = 1e-3;
  /// A certified step below this margin (metres) fails the motion.
  double min_margin = 1e-6;
  /// Most configurations checked for one motion before giving up (invalid).
  int max_checks = 100000;
};

/// What one certification did.
struct MotionCertificate {
  bool valid = false;
  double last_valid = 0.0;  ///< largest checked t in [0, 1] whose state is strictly valid
  int checks = 0;           ///< configurations evaluated (margins or validity); 0 if remembered
};

/// Certified MotionValidator over a ContinuumStateSpace. Thread-safe. It remembers the
/// last 16 motions it certified valid (a certificate depends on the two configurations
/// alone), so a repeated question costs a comparison: planGrasp's verification of the
/// path its simplifier has just certified is mostly that.
class CertifiedMotionValidator : public ompl::base::MotionValidator {
 public:
  CertifiedMotionValidator(const ompl::base::SpaceInformationPtr& si, CollisionCheckerPtr checker,
                           CertifiedMotionOptions options = {});

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

  /// The certification itself on physical configurations (a is assumed valid, as in OMPL).
  MotionCertificate certify(const Configuration& a, const Configuration& b) const;

  const CertifiedMotionOptions& options() const { return options_; }

 private:
  void count(bool valid) const;
  void countLocked(bool valid) const;  ///< count() with count_mutex_ held
  /// How a wrapping motion keeps the distal section off the target (file comment).
  enum class TargetClearance { None, Forgiven, Strict };
  /// certify() after the end state's check (the caller made it and counts it in
  /// `checks_made`), with a -> b's wrapClearance already known.
  MotionCertificate certifyChecked(const Configuration& a, const Configuration& b,
                                   TargetClearance clearance, int checks_made) const;
  /// True when a coarse sample of the motion already holds a state that no certificate
  /// can pass (provedInvalid), so that both checkMotion overloads judge alike.
  bool rejectQuickly(const Configuration& a, const Configuration& b, bool wrap) const;
  /// True when q presses an object or another section, or the target deeper than the
  /// forgiveness (not looked at in a wrapping motion): certification would stop there.
  bool provedInvalid(const Configuration& q, bool wrap) const;
  /// None unless a -> b is a wrapping motion whose bounding circle holds the target.
  TargetClearance wrapClearance(const Configuration& a, const Configuration& b) const;
  /// Whether the target lies within the disk (center, radius) shrunk by the distal need:
  /// Strict, or Forgiven when only by up to f / 2.
  TargetClearance targetWithin(const Eigen::Vector2d& center, double radius) const;

  const ContinuumStateSpace* space_;
  CollisionCheckerPtr checker_;
  CertifiedMotionOptions options_;
  // The target, for wrapping motions: its outline (or circle) and the distal section's
  // required clearance from it; no target when target_index_ < 0.
  int target_index_ = -1;
  std::vector<Eigen::Vector2d> target_outline_;
  Eigen::Vector2d target_center_ = Eigen::Vector2d::Zero();
  double target_radius_ = 0.0;  ///< > 0 for a circle target
  double distal_need_ = 0.0;
  // The motions certified last, newest at recent_next_ - 1: planGrasp verifies the path
  // the simplifier has just certified, and a certificate depends on the two
  // configurations alone, so a repeated question is answered from here. Only valid
  // motions are kept (repeated invalid ones are rare). Guarded by count_mutex_.
  struct RecentMotion {
    Configuration a, b;
  };
  static constexpr std::size_t kRecentMotions = 16;
  /// Whether a -> b is among the recent certified motions (count_mutex_ held).
  bool recentlyCertified(const Configuration& a, const Configuration& b) const;
  void rememberCertified(const Configuration& a, const Configuration& b) const;
  mutable std::array<RecentMotion, kRecentMotions> recent_;
  mutable std::size_t recent_count_ = 0, recent_next_ = 0;
  mutable std::mutex count_mutex_;
};

}  // namespace cgrasp
