/// \file GraspConnect.h
/// GraspConnect, cgrasp's default planner to a grasping configuration. It uses what the
/// grasp problem offers beyond a generic one: a finite, analytic goal set whose grasps all
/// lay the distal section on an object circle (CONVENTIONS.md §4), and a cheap, exact,
/// certified motion check in a 6-D space.
///
/// Approach and wrap. For a grasp g, a pre-grasp is g with only its distal section changed:
/// less curled and shorter. The wrap, pre-grasp -> g, curls and extends the distal section
/// alone, which the certified validator proves clear of the target in closed form
/// (CertifiedMotionValidator.h, "Wrapping motions"): it costs a few checks, where a motion
/// that ends on the target pays a long geometric approach to the contact. Two pre-grasps
/// per grasp: the approach one (curvature scaled by 1 - `uncurl`, length retracted by
/// `retract` towards the shortest) and the tucked one (curvature scaled by `tuck`, length
/// shortest). A grasp whose wraps are blocked is approached straight.
///
/// 1. Direct: the goal's configurations (every sample a GoalSampleableRegion offers, up
///    to a cap; of a lazy GraspGoal, its slots, each evaluated only when reached) are
///    sorted by distance from the start. For each of the nearest
///    `direct_attempts`, three routes are certified in turn, the first free one being the
///    answer: start -> approach pre-grasp -> g; start -> g; and start -> tuck -> tucked
///    pre-grasp -> g, where the tuck is the start with the tucked distal section (curl the
///    distal section in where it is, carry it to the grasp, wrap), which clears obstacles
///    that a sweeping distal section would hit. In a tabletop scene with a few objects
///    most grasps, and the paper's three operations, are reached this way.
/// 2. Via: for `via_attempts` random valid configurations v, each drawn around the
///    midpoint towards the approach end (the approach pre-grasp when its wrap is free,
///    else g) of one of the nearest goals, the motions v -> end and start -> v are
///    certified.
/// 3. Search: bidirectional RRT-Connect (Kuffner & LaValle, ICRA 2000) from the start to
///    a goal tree rooted at the approach ends, for harder scenes; the wrap is appended to
///    its path.
/// Every motion goes through the space information's motion validator, so with cgrasp's
/// certified validator every returned path is certified collision-free. On a state space
/// that is not a ContinuumStateSpace the wrap is skipped (approach straight).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <vector>

#include "cgrasp/planners/PreGrasp.h"

namespace cgrasp {

class GraspConnect : public ompl::base::Planner {
 public:
  explicit GraspConnect(const ompl::base::SpaceInformationPtr& si);
  ~GraspConnect() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Nearest goals whose approach from the start is tried.
  void setDirectAttempts(unsigned int n) { direct_attempts_ = n; }
  unsigned int getDirectAttempts() const { return direct_attempts_; }
  /// Random via configurations tried before the search.
  void setViaAttempts(unsigned int n) { via_attempts_ = n; }
  unsigned int getViaAttempts() const { return via_attempts_; }
  /// How far the approach pre-grasp relaxes the distal curvature towards straight (1:
  /// straight; 0: no approach pre-grasp, the grasp is approached straight).
  /// Fractions outside [0, 1] throw std::out_of_range (so do the two below).
  void setUncurl(double fraction) { uncurl_ = checkedFraction("uncurl", fraction); }
  double getUncurl() const { return uncurl_; }
  /// How far the approach pre-grasp shortens the distal section towards its shortest.
  void setRetract(double fraction) { retract_ = checkedFraction("retract", fraction); }
  double getRetract() const { return retract_; }
  /// The fraction of the grasp's distal curvature the tucked pre-grasp keeps, at the
  /// shortest length (0: no tuck route).
  void setTuck(double curl) { tuck_ = checkedFraction("tuck", curl); }
  double getTuck() const { return tuck_; }
  /// Range of the RRT-Connect phase (0: OMPL's default, 20% of the space's extent).
  void setRange(double range) { range_ = range; }
  double getRange() const { return range_; }
  /// Which phase found the last solution: 1 direct, 2 via, 3 search, 0 none.
  int lastPhase() const { return last_phase_; }

 private:
  static double checkedFraction(const char* name, double value);
  /// A configuration from which a grasp is reached by its wrap alone.
  struct PreGrasp {
    ompl::base::State* state = nullptr;  ///< allocated on first use
    int valid = -1;                      ///< -1 not checked, 0 invalid, 1 valid
    int wrap = -1;                       ///< -1 not checked, 0 blocked, 1 free
  };
  /// A goal configuration, its distance from the start and its two pre-grasps.
  struct Candidate {
    ompl::base::State* state = nullptr;
    double distance = 0.0;
    /// A lazy GraspGoal's slot (-1: a sampled goal state): evaluated on first use.
    long slot = -1;
    /// -1 not evaluated, 0 not a goal member, 1 a goal member, 2 undecided (a member
    /// that is not force closure while force closure is preferred).
    int usable = -1;
    PreGrasp approach;  ///< distal section relaxed by `uncurl` and `retract`
    PreGrasp tucked;    ///< distal section shortest, its curvature scaled by `tuck`
  };
  void collectGoals(const ompl::base::State* start);
  /// True when the candidate is a goal member (a lazy goal's slot is evaluated here, and
  /// the candidate's state becomes the member's).
  /// With `decide`, an undecided candidate is settled (which may evaluate every slot).
  bool usable(Candidate& goal, bool decide = false);
  /// Indices of the first `n` usable candidates in distance order (all when n is 0).
  std::vector<size_t> nearestUsable(size_t n);
  void freeGoals();
  /// True when `pre` (the goal with its distal curvature scaled by `curl` and its length
  /// retracted by `retract` towards the shortest) is valid and its wrap is certified.
  /// Cached in `pre`.
  bool wrapIsFree(const Candidate& goal, PreGrasp& pre, double curl, double retract);
  /// The first half of wrapIsFree: `pre` made and valid (cached).
  bool preGraspIsValid(const Candidate& goal, PreGrasp& pre, double curl, double retract);
  bool approachIsFree(Candidate& goal);
  bool approachIsValid(Candidate& goal);
  /// The motion validator's full check, without its quick rejection by sampling (for
  /// motions that are mostly valid).
  bool certify(const ompl::base::State* from, const ompl::base::State* to) const;
  /// Where an approach to the candidate ends: its pre-grasp when the wrap is free.
  const ompl::base::State* approachEnd(Candidate& goal);
  /// Phase 1 for one goal: true, with the solution added, when a route is free. `tuck` is
  /// scratch space.
  bool reachDirectly(const ompl::base::State* start, Candidate& goal, ompl::base::State* tuck);
  /// The path through `states`, followed by the wrap when it ends on a pre-grasp.
  void addSolution(std::vector<const ompl::base::State*> states, const Candidate& goal);
  ompl::base::PlannerStatus search(const ompl::base::State* start,
                                   const ompl::base::PlannerTerminationCondition& ptc);

  const ContinuumStateSpace* continuum_ = nullptr;
  ompl::base::StateSamplerPtr sampler_;
  std::shared_ptr<ompl::geometric::RRTConnect> search_;
  std::vector<Candidate> goals_;
  unsigned int direct_attempts_ = 24;
  unsigned int via_attempts_ = 24;
  double uncurl_ = 1.0 - kApproachPreGrasp.curl;
  double retract_ = kApproachPreGrasp.retract;
  double tuck_ = kTuckedPreGrasp.curl;
  double range_ = 0.0;
  int last_phase_ = 0;
};

}  // namespace cgrasp
