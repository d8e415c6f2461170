/// \file GraspGoal.h
/// The planner's goal (paper, Sec. V: the path to a grasping configuration): a finite set
/// of grasping configurations as an OMPL GoalSampleableRegion, defined up front and
/// evaluated on demand.
///
/// The set. The count is spread evenly over every feasible (grasp set, case), then over
/// that case's families; each family contributes `share` *slots*, its spread
/// (GraspFamily::enumerate, deterministic for a seed). A slot's member is its spread
/// configuration when `admit` accepts it, else the first of up to `oversample` uniform
/// draws of the family (a stream seeded by the slot) that `admit` accepts, else none. With
/// a `rate` function and `prefer_force_closure`, the goal is the force-closure members when
/// there is any, otherwise every member (CONVENTIONS.md §10). The set is a function of the
/// sets and options alone: the order in which slots are evaluated never changes it.
///
/// Lazy evaluation (Options::lazy, what GraspProblem uses). Construction only enumerates
/// the slots' spread configurations; a slot is admitted (and its member rated) the first
/// time something needs it: member(i) for planners that take the candidates in their own
/// order (GraspConnect, the simplifier's retargeting, nearest to a state first), and
/// find(st) for "which member is this state", which resolves only the slots whose
/// configuration could be st. What needs the whole set evaluates it all, once:
/// maxSampleCount, sampleGoal, distanceGoal, nearestGoal, entries() (BIT* and the informed
/// samplers, RRTConnect). Then sampleGoal walks the set round-robin, force-closure grasps
/// best quality first, and maxSampleCount is the true, finite number of members. Every
/// method is safe to call from several threads at once (PRM's goal thread, pRRT); only
/// readmit() must not overlap with them. Without `lazy` the constructor evaluates the set
/// and throws when it is empty (the original contract).
///
/// The region is the union of closed balls of radius threshold() around the members:
/// distanceGoal is the exact distance to them (a lower bound for the cost-to-go
/// heuristics) and isSatisfied(s) is exactly distanceGoal(s) <= threshold().
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "cgrasp/goals/GraspCases.h"

namespace cgrasp {
class ContinuumStateSpace;
}

namespace cgrasp {

/// How good a grasp is for lifting: force closure and its quality (> 0 only then).
struct GraspRating {
  bool force_closure = false;
  double quality = 0.0;
};

class GraspGoal : public ompl::base::GoalSampleableRegion {
 public:
  struct Options {
    /// Target number of goal configurations; every feasible family gets at least one,
    /// so more are stored when there are more families than this, and fewer when a
    /// family's spread comes back short (GraspFamily::enumerate).
    unsigned int count = 64;
    std::uint64_t seed = 1;
    double threshold = 1e-9;  ///< ball radius in the state space's metric
    /// Keeps only the configurations this accepts (e.g. those a scene leaves free of
    /// collision); empty keeps all.
    std::function<bool(const GraspConfiguration&)> admit;
    /// With `admit`: a family whose spread-out configurations are partly rejected is
    /// topped up with uniform samples, at most `oversample` draws per missing one.
    unsigned int oversample = 8;
    /// With `admit`: when no slot has a member after `oversample` draws, every slot draws
    /// on to this many before the goal is declared empty (a dense scene may leave only a
    /// few free grasps; costs nothing where some grasp is free).
    unsigned int fallback_oversample = 128;
    /// Rates each admitted configuration (empty: every rating is the default, not force
    /// closure). Called at most once per member, when the member is first needed.
    std::function<GraspRating(const GraspConfiguration&)> rate;
    /// With `rate`: when some admitted configuration is force closure, keep only those,
    /// highest quality first; otherwise keep all. False keeps all in the order found.
    bool prefer_force_closure = true;
    /// A family's spread is chosen among `spread_per_slot` x share + 4 deterministic
    /// samples (GraspFamily::enumerate; its own default is 12 x k + 16).
    int spread_per_slot = 2;
    /// Evaluate slots on demand (see the file comment); false evaluates them all at
    /// construction, which throws when none is admitted.
    bool lazy = false;
  };

  /// One stored goal: the grasping configuration and which grasp set it came from.
  struct Entry {
    GraspConfiguration grasp;
    int set_index = 0;
    GraspRating rating;
  };

  /// The space information's state space must be a ContinuumStateSpace of the arm the
  /// sets were solved for. Throws InputError when no set has a feasible case, or (not
  /// lazy) when `admit` accepts none of the configurations offered.
  GraspGoal(const ompl::base::SpaceInformationPtr& si, const std::vector<GraspSet>& sets,
            const Options& options);
  GraspGoal(const ompl::base::SpaceInformationPtr& si, const std::vector<GraspSet>& sets)
      : GraspGoal(si, sets, Options{}) {}
  ~GraspGoal() override;
  GraspGoal(const GraspGoal&) = delete;
  GraspGoal& operator=(const GraspGoal&) = delete;

  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override;
  double distanceGoal(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st, double* distance) const override;

  /// Index into entries() of the member nearest `st` (and its distance). Evaluates all.
  std::size_t nearestGoal(const ompl::base::State* st, double* distance = nullptr) const;
  /// The grasp case of the member `st` satisfies, else 0.
  int caseOf(const ompl::base::State* st) const;
  /// Every member, force-closure ones best first when preferred. Evaluates all.
  const std::vector<Entry>& entries() const;
  /// How many configurations were admitted before the force-closure preference, and how
  /// many of them are force closure. Evaluate all.
  std::size_t admittedCount() const;
  std::size_t forceClosureCount() const;
  /// The state of entries()[i].
  const ompl::base::State* goalState(std::size_t i) const;

  // --- Lazy access (what a planner that orders the candidates itself uses) ---
  /// Number of slots (an upper bound on the number of members).
  std::size_t slotCount() const { return slots_.size(); }
  /// Slot i's spread configuration as a state: where its member is, or near it (a
  /// replacement draw of the same family), or nothing; for ordering, not a goal state.
  const ompl::base::State* slotState(std::size_t i) const;
  /// Slot i's member when it belongs to the goal (admitted and, when force closure is
  /// preferred, force closure or the fallback applies), else null; evaluates what it must.
  const Entry* member(std::size_t i) const;
  /// member(i) without settling the force-closure preference: Member (in the goal),
  /// None, or Undecided (a member that is not force closure while force closure is
  /// preferred and no force-closure member is known yet; member(i) then decides, which may
  /// evaluate every slot). Lets a planner try force-closure members first.
  enum class Membership { None, Member, Undecided };
  Membership membership(std::size_t i) const;
  /// The state of slot i's member (valid once member(i) returned non-null).
  const ompl::base::State* memberState(std::size_t i) const;
  /// The goal member within threshold() of `st`, or null: exact, evaluating only the
  /// slots that could hold st (and everything only when some slot's member is unknown and
  /// none matched).
  const Entry* find(const ompl::base::State* st) const;
  /// True when the goal has at least one member (evaluates slots until one is found).
  bool anyMember() const;
  /// How many slots have been evaluated (admitted or rejected) since construction or the
  /// last readmit().
  std::size_t evaluatedCount() const;
  /// True once the whole set has been evaluated.
  bool evaluated() const { return complete_.load(std::memory_order_acquire); }

  /// Replaces the admission test (the scene changed; the sets and ratings still hold)
  /// and forgets every verdict except those `unchanged` says still hold: a configuration
  /// far from everything that moved keeps its verdict, so re-evaluating its slot costs
  /// nothing. Ratings are kept. Not thread-safe: call it between plans.
  void readmit(std::function<bool(const GraspConfiguration&)> admit,
               const std::function<bool(const GraspConfiguration&)>& unchanged);

 private:
  struct Slot;
  struct Family;
  bool resolveLocked(std::size_t i) const;  // true when slot i has a member
  bool inGoalLocked(std::size_t i) const;   // member and preferred
  bool anyForceClosureLocked() const;
  void completeLocked() const;
  void complete() const;
  const Entry* findLocked(const ompl::base::State* st) const;

  Options options_;
  const ContinuumStateSpace* space_ = nullptr;
  std::vector<std::unique_ptr<Family>> families_;
  std::vector<std::unique_ptr<Slot>> slots_;
  mutable std::mutex mutex_;
  mutable int any_force_closure_ = -1;  // -1 unknown
  mutable int stage_ = 0;               // 1: no member in the first draws, drawing on
  bool enterFallbackLocked() const;     // true when it moved to stage 1
  mutable std::atomic<bool> complete_{false};
  mutable std::vector<Entry> entries_;
  mutable std::vector<const ompl::base::State*> states_;
  mutable std::vector<std::size_t> member_slots_;  ///< the slot of each of entries_
  mutable std::size_t admitted_ = 0;
  mutable std::size_t force_closure_ = 0;
  mutable std::atomic<unsigned int> next_{0};
};

}  // namespace cgrasp
