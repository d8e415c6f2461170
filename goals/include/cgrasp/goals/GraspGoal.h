/// \file GraspGoal.h
/// The planner's goal (paper, Sec. V: the path to a grasping configuration): a finite,
/// precomputed set of grasping configurations as an OMPL GoalSampleableRegion.
///
/// The goal region is the union of closed balls, in the ContinuumStateSpace metric, of
/// radius threshold() around N stored grasping configurations spread over every feasible
/// case and every family of the given grasp sets (GraspFamily::enumerate, deterministic
/// for a seed). distanceGoal is the exact distance to the stored set (a linear scan),
/// hence a lower bound on the distance to every point of the region plus the threshold,
/// and isSatisfied(s) is exactly distanceGoal(s) <= threshold(). maxSampleCount is the
/// true number of stored configurations: BIT* pulls them all at set-up and informed
/// samplers allocate that many states. sampleGoal walks the stored set round-robin with
/// an atomic index, so PRM's goal thread and parallel planners may call it concurrently.
///
/// With a `rate` function (e.g. force closure and quality, ForceClosure.h) every admitted
/// configuration is rated, and with `prefer_force_closure` the goal keeps only the
/// force-closure ones, best quality first (so the round-robin starts with the best), when
/// there is any; otherwise it keeps them all (CONVENTIONS.md §10).
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "cgrasp/goals/GraspCases.h"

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
    /// so more are stored when there are more families than this.
    unsigned int count = 64;
    std::uint64_t seed = 1;
    double threshold = 1e-9;  ///< ball radius in the state space's metric
    /// Keeps only the configurations this accepts (e.g. those a scene leaves free of
    /// collision); empty keeps all.
    std::function<bool(const GraspConfiguration&)> admit;
    /// With `admit`: a family whose spread-out configurations are partly rejected is
    /// topped up with uniform samples, at most `oversample` draws per missing one.
    unsigned int oversample = 8;
    /// Rates each admitted configuration (empty: every rating is the default, not force
    /// closure). Called once per stored configuration, at construction.
    std::function<GraspRating(const GraspConfiguration&)> rate;
    /// With `rate`: when some admitted configuration is force closure, keep only those,
    /// highest quality first; otherwise keep all. False keeps all in the order found.
    bool prefer_force_closure = true;
  };

  /// One stored goal: the grasping configuration and which grasp set it came from.
  struct Entry {
    GraspConfiguration grasp;
    int set_index = 0;
    GraspRating rating;
  };

  /// The space information's state space must be a ContinuumStateSpace of the arm the
  /// sets were solved for. Throws InputError when no set has a feasible case or `admit`
  /// accepts none of the configurations offered.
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

  /// Index of the stored goal nearest `st` (and its distance).
  std::size_t nearestGoal(const ompl::base::State* st, double* distance = nullptr) const;
  /// The grasp case of the nearest stored goal when `st` satisfies the goal, else 0.
  int caseOf(const ompl::base::State* st) const;
  const std::vector<Entry>& entries() const { return entries_; }
  /// How many configurations were admitted before the force-closure preference, and how
  /// many of them are force closure.
  std::size_t admittedCount() const { return admitted_; }
  std::size_t forceClosureCount() const { return force_closure_; }
  const ompl::base::State* goalState(std::size_t i) const { return states_[i]; }

 private:
  std::vector<Entry> entries_;
  std::vector<ompl::base::State*> states_;
  std::size_t admitted_ = 0;
  std::size_t force_closure_ = 0;
  mutable std::atomic<unsigned int> next_{0};
};

}  // namespace cgrasp
