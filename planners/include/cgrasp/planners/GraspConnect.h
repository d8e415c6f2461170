/// \file GraspConnect.h
/// GraspConnect, cgrasp's default planner to a grasping configuration. It uses what the
/// grasp problem offers beyond a generic one: a finite, analytic goal set and a cheap,
/// exact, certified motion check in a 6-D space.
///
/// 1. Direct: the goal's configurations (every sample a GoalSampleableRegion offers, up
///    to a cap) that are valid are sorted by distance from the start, and the straight
///    motion to each of the nearest `direct_attempts` is certified; the first free one is
///    the answer. In a tabletop scene with a few objects most grasps are reached this
///    way, with a handful of motion checks and near-minimal path length.
/// 2. Via: for `via_attempts` random valid configurations v, each drawn around the
///    midpoint towards one of the nearest goals g, the two motions v -> g and start -> v
///    are certified (the one near the grasp first: it fails most often).
/// 3. Search: bidirectional RRT-Connect (Kuffner & LaValle, ICRA 2000) between the start
///    and a goal tree rooted at the goal configurations, for harder scenes.
/// Every motion goes through the space information's motion validator, so with cgrasp's
/// certified validator every returned path is certified collision-free.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <vector>

namespace cgrasp {

class GraspConnect : public ompl::base::Planner {
 public:
  explicit GraspConnect(const ompl::base::SpaceInformationPtr& si);
  ~GraspConnect() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;

  /// Nearest goals whose straight motion from the start is tried.
  void setDirectAttempts(unsigned int n) { direct_attempts_ = n; }
  unsigned int getDirectAttempts() const { return direct_attempts_; }
  /// Random via configurations tried before the search.
  void setViaAttempts(unsigned int n) { via_attempts_ = n; }
  unsigned int getViaAttempts() const { return via_attempts_; }
  /// Range of the RRT-Connect phase (0: OMPL's default, 20% of the space's extent).
  void setRange(double range) { range_ = range; }
  double getRange() const { return range_; }
  /// Which phase found the last solution: 1 direct, 2 via, 3 search, 0 none.
  int lastPhase() const { return last_phase_; }

 private:
  struct Candidate {
    ompl::base::State* state;
    double distance;
  };
  void collectGoals(const ompl::base::State* start);
  void freeGoals();
  void addSolution(const std::vector<const ompl::base::State*>& states);

  ompl::base::StateSamplerPtr sampler_;
  std::shared_ptr<ompl::geometric::RRTConnect> search_;
  std::vector<Candidate> goals_;
  unsigned int direct_attempts_ = 24;
  unsigned int via_attempts_ = 24;
  double range_ = 0.0;
  int last_phase_ = 0;
};

}  // namespace cgrasp
