/// \file RAMP.h
/// RAMP, real-time adaptive motion planning: the planner the paper uses for the path to
/// a grasping configuration (its ref. [12], Xiao & Vatcha, "Real-time Adaptive Motion
/// Planning for a Continuum Manipulator", IROS 2010, built on Vannoy & Xiao, "Real-Time
/// Adaptive Motion Planning (RAMP) of Mobile Manipulators in Dynamic Environments With
/// Unforeseen Changes", IEEE T-RO 24(5), 2008).
///
/// A population of trajectories, each a chain of knot configurations from the start to a
/// goal configuration, evolves by modification operators; a feasible trajectory is ranked
/// by its cost, an infeasible one by a penalty Q / (distance travelled before its first
/// collision), so that members that collide late rank above those that collide early.
///
/// Taken from the original (as far as its public description and the one public
/// implementation go): the population of 5-10 members seeded with 1-4 random interior
/// knots; the operators insert, delete, change, swap, one-point crossover keeping both
/// children, and repair of the first collision; fitness 1 / (cost + penalty) with Q about
/// 1e3; replacement of a random member other than the best, where an infeasible newcomer
/// never replaces a feasible member; planning that continues across calls to solve(), so
/// the population adapts when obstacles move between planning cycles (each call
/// re-evaluates every member against the current validity checker, and a new start state
/// re-anchors every member at it, as at the start of a control cycle).
///
/// Where it differs: it runs in configuration space (kappa, s per section) rather than a
/// mobile base's workspace; cost is the optimisation objective's path cost (by default
/// the state space's length, which tracks backbone motion) instead of duration, energy
/// and manipulability, because time parameterisation is the hardware layer's job;
/// feasibility is decided by the (certified) motion validator instead of a swept-volume
/// test at control rate; new knots are drawn near the segment or knot they replace
/// rather than anywhere in the workspace, which matters in a 6-D space; parents are
/// chosen by binary tournament rather than uniformly, which the original's random
/// choice lacks and a 6-D search needs for selection pressure; a further
/// "retarget" operator redraws a member's goal from the goal region (the T-RO paper's
/// partially specified goals); a "wrap" operator, and the second and third seeds, put the
/// member's goal behind its pre-grasp (and a tuck before that; PreGrasp.h), the grasping
/// structure GraspConnect uses, since a wrapping motion is certified cheaply and a tucked
/// distal section clears obstacles a sweeping one hits (skipped on a state space that is
/// not a ContinuumStateSpace); a population that has not improved for 500 generations
/// keeps its best member and redraws the others; sub-populations are not used; sensing and control
/// cycles belong to the caller (call solve() once per planning cycle).
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <vector>

namespace cgrasp {

class ContinuumStateSpace;

class RAMP : public ompl::base::Planner {
 public:
  explicit RAMP(const ompl::base::SpaceInformationPtr& si);
  ~RAMP() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Members of the population (5-10 in the original).
  void setPopulationSize(unsigned int n) { population_size_ = n; }
  unsigned int getPopulationSize() const { return population_size_; }
  /// Most interior knots a trajectory may have.
  void setMaxKnots(unsigned int n) { max_knots_ = n; }
  unsigned int getMaxKnots() const { return max_knots_; }
  /// Q of the infeasibility penalty Q / (length before the first collision).
  void setPenalty(double q) { penalty_ = q; }
  double getPenalty() const { return penalty_; }
  /// Generations run so far (over every call to solve()).
  unsigned long long generations() const { return generations_; }
  /// Generations after which solve() returns once a feasible member exists even when
  /// the objective is not yet satisfied; 0 returns at the first feasible member.
  void setImprovementGenerations(unsigned int n) { improvement_generations_ = n; }
  unsigned int getImprovementGenerations() const { return improvement_generations_; }
  /// Generations without a better best member after which every other member is redrawn
  /// at random (random immigrants: a population stuck behind one obstacle starts over).
  void setStagnationGenerations(unsigned int n) { stagnation_generations_ = n; }
  unsigned int getStagnationGenerations() const {
    return static_cast<unsigned int>(stagnation_generations_);
  }

 private:
  struct Trajectory {
    std::vector<ompl::base::State*> knots;  ///< start, interior knots, goal
    bool feasible = false;
    double cost = 0.0;          ///< objective cost when feasible
    double collision_at = 0.0;  ///< path length travelled before the first collision
    double fitness = 0.0;
    ompl::base::State* last_valid = nullptr;  ///< last valid state before the collision
    size_t last_valid_segment = 0;
    double collision_fraction = 0.0;  ///< where on that segment the collision starts
  };

  Trajectory makeRandomTrajectory(const ompl::base::State* start);
  Trajectory copyTrajectory(const Trajectory& t) const;
  void freeTrajectory(Trajectory& t) const;
  void evaluate(Trajectory& t);
  /// Applies one randomly chosen operator to a copy of a random member and offers the
  /// offspring to the population. The operators (the original's, and two of cgrasp's):
  void generation();
  /// Insert: a knot on a random segment (false when the trajectory has max_knots_).
  bool insertKnot(Trajectory& t);
  /// A knot after knot `after`: near its segment, or anywhere (half the time).
  void insertKnotAfter(Trajectory& t, size_t after);
  /// Delete: a random interior knot (false when there is none).
  bool deleteKnot(Trajectory& t);
  /// Change: an interior knot moved near where it was (a knot inserted if there is none).
  void changeKnot(Trajectory& t);
  /// Swap: two interior knots exchanged (a knot inserted if there are fewer than two).
  void swapKnots(Trajectory& t);
  /// Crossover: `child` becomes parent's head + another member's tail; the mirror child
  /// is offered too. False when `child` has too many knots (it is then to be dropped).
  bool crossover(const Trajectory& parent, Trajectory& child);
  /// Repair: `child` becomes an infeasible member with a detour knot around its first
  /// collision (an ordinary insertion when none is infeasible or there is no room).
  void repairCollision(Trajectory& child);
  /// Retarget: the goal knot becomes another goal state.
  void retarget(Trajectory& t);
  /// A random interior knot's index (the trajectory must have one).
  size_t randomInterior(const Trajectory& t);
  void offer(Trajectory child);
  size_t bestIndex() const;
  /// Binary tournament: the fitter of two random members.
  size_t tournament();
  ompl::base::State* sampleKnotNear(const ompl::base::State* centre, double distance);
  ompl::base::State* newGoalState();
  bool reanchor(const ompl::base::State* start);
  /// Inserts the goal's pre-grasp before it (tucked, with the tuck of the knot before;
  /// else the approach one); false when there is no room or no pre-grasp.
  bool insertWrap(Trajectory& t, bool tuck);

  const ContinuumStateSpace* continuum_ = nullptr;
  ompl::base::StateSamplerPtr sampler_;
  ompl::base::OptimizationObjectivePtr objective_;
  ompl::RNG rng_;
  std::vector<Trajectory> population_;
  ompl::base::State* start_ = nullptr;
  unsigned int population_size_ = 8;
  unsigned int max_knots_ = 5;
  double penalty_ = 1e3;
  unsigned int improvement_generations_ = 0;
  unsigned long long generations_ = 0;
  unsigned long long stagnation_generations_ = 500;
};

}  // namespace cgrasp
