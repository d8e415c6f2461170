#include "cgrasp/planners/RAMP.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <limits>

#include "cgrasp/planners/PreGrasp.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

RAMP::RAMP(const ob::SpaceInformationPtr& si) : ob::Planner(si, "RAMP") {
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.canReportIntermediateSolutions = false;
  declareParam<unsigned int>("population_size", this, &RAMP::setPopulationSize,
                             &RAMP::getPopulationSize, "2:1:50");
  declareParam<unsigned int>("max_knots", this, &RAMP::setMaxKnots, &RAMP::getMaxKnots, "1:1:20");
  declareParam<double>("penalty", this, &RAMP::setPenalty, &RAMP::getPenalty, "1.:100.:100000.");
  declareParam<unsigned int>("improvement_generations", this, &RAMP::setImprovementGenerations,
                             &RAMP::getImprovementGenerations, "0:10:10000");
  declareParam<unsigned int>("stagnation_generations", this, &RAMP::setStagnationGenerations,
                             &RAMP::getStagnationGenerations, "1:50:100000");
  addPlannerProgressProperty("generations INTEGER",
                             [this] { return std::to_string(generations_); });
  addPlannerProgressProperty("best cost REAL", [this] {
    const size_t b = bestIndex();
    return (b < population_.size() && population_[b].feasible)
               ? std::to_string(population_[b].cost)
               : std::to_string(std::numeric_limits<double>::infinity());
  });
}

RAMP::~RAMP() {
  clear();
}

void RAMP::setup() {
  ob::Planner::setup();
  continuum_ = dynamic_cast<const ContinuumStateSpace*>(si_->getStateSpace().get());
  sampler_ = si_->allocStateSampler();
  objective_ = pdef_ && pdef_->hasOptimizationObjective()
                   ? pdef_->getOptimizationObjective()
                   : std::make_shared<ob::PathLengthOptimizationObjective>(si_);
}

void RAMP::clear() {
  ob::Planner::clear();
  for (auto& t : population_) freeTrajectory(t);
  population_.clear();
  if (start_ != nullptr) si_->freeState(start_);
  start_ = nullptr;
  generations_ = 0;
}

void RAMP::freeTrajectory(Trajectory& t) const {
  for (ob::State* s : t.knots) si_->freeState(s);
  t.knots.clear();
  if (t.last_valid != nullptr) si_->freeState(t.last_valid);
  t.last_valid = nullptr;
}

RAMP::Trajectory RAMP::copyTrajectory(const Trajectory& t) const {
  Trajectory c;
  for (const ob::State* s : t.knots) c.knots.push_back(si_->cloneState(s));
  return c;
}

ob::State* RAMP::sampleKnotNear(const ob::State* centre, double distance) {
  ob::State* s = si_->allocState();
  // A few tries for a valid knot: an invalid one only wastes the offspring.
  for (int attempt = 0; attempt < 10; ++attempt) {
    sampler_->sampleUniformNear(s, centre, distance);
    si_->enforceBounds(s);
    if (si_->isValid(s)) break;
  }
  return s;
}

ob::State* RAMP::newGoalState() {
  ob::State* g = si_->allocState();
  pdef_->getGoal()->as<ob::GoalSampleableRegion>()->sampleGoal(g);
  return g;
}

bool RAMP::insertWrap(Trajectory& t, bool tuck) {
  // Knots before the goal: its pre-grasp, and the tuck of the knot before that.
  if (continuum_ == nullptr || t.knots.size() - 2 + (tuck ? 2 : 1) > max_knots_) return false;
  const ob::State* goal = t.knots.back();
  ob::State* pre = si_->allocState();
  const PreGraspShape shape = tuck ? kTuckedPreGrasp : kApproachPreGrasp;
  if (!makePreGrasp(*continuum_, goal, shape.curl, shape.retract, pre)) {
    si_->freeState(pre);
    return false;
  }
  const auto at = t.knots.end() - 1;
  if (tuck) {
    ob::State* tucked = si_->allocState();
    makeTuck(*continuum_, t.knots[t.knots.size() - 2], pre, tucked);
    t.knots.insert(t.knots.insert(at, pre), tucked);
  } else {
    t.knots.insert(at, pre);
  }
  return true;
}

RAMP::Trajectory RAMP::makeRandomTrajectory(const ob::State* start) {
  Trajectory t;
  t.knots.push_back(si_->cloneState(start));
  ob::State* goal = newGoalState();
  // The second and third members approach and wrap (tucked, then through the approach
  // pre-grasp), as GraspConnect's routes do.
  if (population_.size() == 1 || population_.size() == 2) {
    t.knots.push_back(goal);
    if (insertWrap(t, population_.size() == 1)) return t;
    t.knots.pop_back();
  }
  // The first member is the direct motion; the others get 1-4 knots drawn around the
  // straight line, spread by the line's length, so they start out diverse yet sane.
  const unsigned interior = population_.empty() ? 0U : 1U + rng_.uniformInt(0, 3);
  const double spread = si_->distance(start, goal) / (interior + 1.0);
  ob::State* on_line = si_->allocState();
  for (unsigned k = 1; k <= interior; ++k) {
    si_->getStateSpace()->interpolate(start, goal, k / (interior + 1.0), on_line);
    t.knots.push_back(sampleKnotNear(on_line, spread));
  }
  si_->freeState(on_line);
  t.knots.push_back(goal);
  return t;
}

void RAMP::evaluate(Trajectory& t) {
  if (t.last_valid != nullptr) si_->freeState(t.last_valid);
  t.last_valid = nullptr;
  t.feasible = true;
  double travelled = 0.0;
  ob::Cost cost = objective_->identityCost();
  ob::State* scratch = si_->allocState();
  for (size_t i = 0; i + 1 < t.knots.size(); ++i) {
    const double segment = si_->distance(t.knots[i], t.knots[i + 1]);
    std::pair<ob::State*, double> last_valid(scratch, 0.0);
    if (!si_->checkMotion(t.knots[i], t.knots[i + 1], last_valid)) {
      t.feasible = false;
      t.collision_at = travelled + last_valid.second * segment;
      t.collision_fraction = last_valid.second;
      t.last_valid = si_->cloneState(scratch);
      t.last_valid_segment = i;
      break;
    }
    travelled += segment;
    cost = objective_->combineCosts(cost, objective_->motionCost(t.knots[i], t.knots[i + 1]));
  }
  si_->freeState(scratch);
  double length = 0.0;
  for (size_t i = 0; i + 1 < t.knots.size(); ++i)
    length += si_->distance(t.knots[i], t.knots[i + 1]);
  if (t.feasible) {
    t.cost = cost.value();
    t.fitness = 1.0 / (t.cost + 1e-12);
  } else {
    // Later collisions rank higher; the length term breaks ties among equally late ones.
    t.cost = std::numeric_limits<double>::infinity();
    t.fitness = 1.0 / (length + penalty_ / std::max(t.collision_at, 1e-9));
  }
}

size_t RAMP::tournament() {
  const auto pick = [this] {
    return static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(population_.size()) - 1));
  };
  const size_t a = pick(), b = pick();
  return population_[a].fitness >= population_[b].fitness ? a : b;
}

size_t RAMP::bestIndex() const {
  size_t best = population_.size();
  for (size_t i = 0; i < population_.size(); ++i) {
    if (best == population_.size() || population_[i].fitness > population_[best].fitness) best = i;
  }
  return best;
}

void RAMP::offer(Trajectory child) {
  evaluate(child);
  if (population_.size() < population_size_) {
    population_.push_back(std::move(child));
    return;
  }
  const size_t best = bestIndex();
  size_t victim = rng_.uniformInt(0, static_cast<int>(population_.size()) - 1);
  if (victim == best) victim = (victim + 1) % population_.size();
  if ((!child.feasible && population_[victim].feasible) || victim == best) {
    freeTrajectory(child);
    return;
  }
  freeTrajectory(population_[victim]);
  population_[victim] = std::move(child);
}

size_t RAMP::randomInterior(const Trajectory& t) {
  return 1 + static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(t.knots.size()) - 3));
}

void RAMP::insertKnotAfter(Trajectory& t, size_t after) {
  ob::State* mid = si_->allocState();
  si_->getStateSpace()->interpolate(t.knots[after], t.knots[after + 1], 0.5, mid);
  // Half the insertions explore: a knot anywhere within the whole space's extent, as the
  // original's random knots are; the other half refine near the segment.
  const double d = rng_.uniform01() < 0.5 ? si_->getMaximumExtent()
                                          : 0.5 * si_->distance(t.knots[after], t.knots[after + 1]);
  ob::State* knot = sampleKnotNear(mid, std::max(d, 1e-3 * si_->getMaximumExtent()));
  si_->freeState(mid);
  t.knots.insert(t.knots.begin() + static_cast<long>(after) + 1, knot);
}

bool RAMP::insertKnot(Trajectory& t) {
  if (t.knots.size() - 2 >= max_knots_) return false;
  insertKnotAfter(t, static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(t.knots.size()) - 2)));
  return true;
}

bool RAMP::deleteKnot(Trajectory& t) {
  if (t.knots.size() <= 2) return false;
  const size_t k = randomInterior(t);
  si_->freeState(t.knots[k]);
  t.knots.erase(t.knots.begin() + static_cast<long>(k));
  return true;
}

void RAMP::changeKnot(Trajectory& t) {
  if (t.knots.size() <= 2) {
    insertKnotAfter(t, 0);
    return;
  }
  const size_t k = randomInterior(t);
  const double d =
      std::max(si_->distance(t.knots[k - 1], t.knots[k]), 1e-3 * si_->getMaximumExtent());
  ob::State* knot = sampleKnotNear(t.knots[k], 0.5 * d);
  si_->freeState(t.knots[k]);
  t.knots[k] = knot;
}

void RAMP::swapKnots(Trajectory& t) {
  if (t.knots.size() - 2 < 2) {
    insertKnotAfter(t, 0);
    return;
  }
  const size_t a = randomInterior(t);
  std::swap(t.knots[a], t.knots[randomInterior(t)]);
}

bool RAMP::crossover(const Trajectory& parent, Trajectory& child) {
  const Trajectory& other = population_[static_cast<size_t>(
      rng_.uniformInt(0, static_cast<int>(population_.size()) - 1))];
  // One-point crossover: child = parent's head + other's tail, and the mirror child.
  const size_t cut_a =
      1 + static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(parent.knots.size()) - 2));
  const size_t cut_b =
      1 + static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(other.knots.size()) - 2));
  Trajectory second;
  for (size_t i = 0; i < cut_b; ++i) second.knots.push_back(si_->cloneState(other.knots[i]));
  for (size_t i = cut_a; i < parent.knots.size(); ++i)
    second.knots.push_back(si_->cloneState(parent.knots[i]));
  freeTrajectory(child);
  for (size_t i = 0; i < cut_a; ++i) child.knots.push_back(si_->cloneState(parent.knots[i]));
  for (size_t i = cut_b; i < other.knots.size(); ++i)
    child.knots.push_back(si_->cloneState(other.knots[i]));
  if (second.knots.size() - 2 <= max_knots_)
    offer(std::move(second));
  else
    freeTrajectory(second);
  return child.knots.size() - 2 <= max_knots_;
}

void RAMP::repairCollision(Trajectory& child) {
  std::vector<size_t> infeasible;
  for (size_t i = 0; i < population_.size(); ++i) {
    if (!population_[i].feasible && population_[i].last_valid != nullptr) infeasible.push_back(i);
  }
  if (infeasible.empty() || child.knots.size() - 2 >= max_knots_) {
    insertKnotAfter(
        child, static_cast<size_t>(rng_.uniformInt(0, static_cast<int>(child.knots.size()) - 2)));
    return;
  }
  freeTrajectory(child);
  const Trajectory& sick = population_[infeasible[static_cast<size_t>(
      rng_.uniformInt(0, static_cast<int>(infeasible.size()) - 1))]];
  child = copyTrajectory(sick);
  const size_t seg = sick.last_valid_segment;
  // A detour knot around the collision: valid states drawn at growing radii around the
  // first invalid configuration on the segment, the smallest radius that has one.
  ob::State* hit = si_->allocState();
  const double d = si_->distance(child.knots[seg], child.knots[seg + 1]);
  const double past =
      std::min(1.0, sick.collision_fraction + 1e-3 * si_->getMaximumExtent() / std::max(d, 1e-12));
  si_->getStateSpace()->interpolate(child.knots[seg], child.knots[seg + 1], past, hit);
  // Prefer a bridge (valid motions to and from the knot); else keep the first valid knot.
  ob::State* knot = si_->allocState();
  ob::State* fallback = nullptr;
  bool bridged = false;
  for (double radius = 2e-2 * si_->getMaximumExtent();
       !bridged && radius <= si_->getMaximumExtent(); radius *= 2.0) {
    for (int attempt = 0; attempt < 4 && !bridged; ++attempt) {
      sampler_->sampleUniformNear(knot, hit, radius);
      si_->enforceBounds(knot);
      if (!si_->isValid(knot)) continue;
      if (fallback == nullptr) fallback = si_->cloneState(knot);
      bridged =
          si_->checkMotion(child.knots[seg], knot) && si_->checkMotion(knot, child.knots[seg + 1]);
    }
  }
  if (!bridged && fallback != nullptr) si_->copyState(knot, fallback);
  if (fallback != nullptr) si_->freeState(fallback);
  si_->freeState(hit);
  child.knots.insert(child.knots.begin() + static_cast<long>(seg) + 1, knot);
}

void RAMP::retarget(Trajectory& t) {
  si_->freeState(t.knots.back());
  t.knots.back() = newGoalState();
}

void RAMP::generation() {
  ++generations_;
  enum Operator { kInsert, kDelete, kChange, kSwap, kCrossover, kRepair, kWrap, kRetarget, kCount };
  const auto op = static_cast<Operator>(rng_.uniformInt(0, kCount - 1));
  const Trajectory& parent = population_[static_cast<size_t>(
      rng_.uniformInt(0, static_cast<int>(population_.size()) - 1))];
  Trajectory child = copyTrajectory(parent);
  // An operator that cannot apply (nothing to delete, no room to insert or wrap) gives
  // way to the next one, as the original's operators do.
  switch (op) {
    case kDelete:
      if (!deleteKnot(child) && !insertKnot(child)) changeKnot(child);
      break;
    case kInsert:
      if (!insertKnot(child)) changeKnot(child);
      break;
    case kChange:
      changeKnot(child);
      break;
    case kSwap:
      swapKnots(child);
      break;
    case kCrossover:
      if (!crossover(parent, child)) {
        freeTrajectory(child);
        return;
      }
      break;
    case kRepair:
      repairCollision(child);
      break;
    case kWrap:
      if (!insertWrap(child, rng_.uniform01() < 0.5)) retarget(child);
      break;
    case kRetarget:
    case kCount:
      retarget(child);
      break;
  }
  offer(std::move(child));
}

bool RAMP::reanchor(const ob::State* start) {
  if (start_ != nullptr && si_->equalStates(start_, start)) return false;
  if (start_ == nullptr) start_ = si_->allocState();
  si_->copyState(start_, start);
  for (auto& t : population_) si_->copyState(t.knots.front(), start);
  return true;
}

ob::PlannerStatus RAMP::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (dynamic_cast<const ob::GoalSampleableRegion*>(pdef_->getGoal().get()) == nullptr) {
    OMPL_ERROR("%s: the goal must be a GoalSampleableRegion", getName().c_str());
    return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  // Re-read the start every cycle: the caller moves it to where the arm will be.
  pis_.restart();
  const ob::State* start = pis_.nextStart();
  if (start == nullptr && start_ == nullptr) {
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (start != nullptr) reanchor(start);
  // A new planning cycle: the world may have changed, so every member is judged anew.
  for (auto& t : population_) evaluate(t);
  while (population_.size() < population_size_ && !ptc) {
    Trajectory t = makeRandomTrajectory(start_);
    evaluate(t);
    population_.push_back(std::move(t));
  }

  unsigned long long first_feasible = 0;
  bool have_feasible = false;
  double best_fitness = 0.0;
  unsigned long long improved_at = generations_;
  while (!ptc) {
    const size_t b = bestIndex();
    if (population_[b].fitness > best_fitness * (1.0 + 1e-9)) {
      best_fitness = population_[b].fitness;
      improved_at = generations_;
    } else if (generations_ - improved_at > stagnation_generations_) {
      // A stagnant population (every member stuck behind the same obstacle): keep the
      // best, redraw the rest, as random immigrants do in a genetic algorithm.
      for (size_t i = 0; i < population_.size(); ++i) {
        if (i == b) continue;
        freeTrajectory(population_[i]);
        population_[i] = makeRandomTrajectory(start_);
        evaluate(population_[i]);
      }
      improved_at = generations_;
    }
    if (b < population_.size() && population_[b].feasible) {
      if (!have_feasible) first_feasible = generations_;
      have_feasible = true;
      if (objective_->isSatisfied(ob::Cost(population_[b].cost)) ||
          generations_ - first_feasible >= improvement_generations_) {
        break;
      }
    }
    generation();
  }

  const size_t b = bestIndex();
  if (b >= population_.size()) return ob::PlannerStatus::TIMEOUT;
  const Trajectory& best = population_[b];
  auto path = std::make_shared<og::PathGeometric>(si_);
  if (best.feasible) {
    for (const ob::State* s : best.knots) path->append(s);
    ob::PlannerSolution solution(path);
    solution.setPlannerName(getName());
    solution.setOptimized(objective_, ob::Cost(best.cost),
                          objective_->isSatisfied(ob::Cost(best.cost)));
    pdef_->addSolutionPath(solution);
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  // No feasible member: the valid prefix of the best one, as an approximate solution.
  for (size_t i = 0; i <= best.last_valid_segment; ++i) path->append(best.knots[i]);
  path->append(best.last_valid);
  double distance = 0.0;
  pdef_->getGoal()->isSatisfied(best.last_valid, &distance);
  pdef_->addSolutionPath(path, true, distance, getName());
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void RAMP::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  for (const auto& t : population_) {
    for (size_t i = 0; i + 1 < t.knots.size(); ++i) {
      if (i == 0) data.addStartVertex(ob::PlannerDataVertex(t.knots[0]));
      data.addEdge(ob::PlannerDataVertex(t.knots[i]), ob::PlannerDataVertex(t.knots[i + 1]));
    }
    if (t.feasible) data.addGoalVertex(ob::PlannerDataVertex(t.knots.back()));
  }
}

}  // namespace cgrasp
