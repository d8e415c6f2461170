#include "cgrasp/planners/GraspConnect.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "cgrasp/goals/GraspGoal.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// Goal regions with huge or unbounded sample counts (lazy samplers) are read this far.
constexpr unsigned int kMaxGoalSamples = 1024;
}  // namespace

GraspConnect::GraspConnect(const ob::SpaceInformationPtr& si) : ob::Planner(si, "GraspConnect") {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = true;
  declareParam<unsigned int>("direct_attempts", this, &GraspConnect::setDirectAttempts,
                             &GraspConnect::getDirectAttempts, "0:1:1000");
  declareParam<unsigned int>("via_attempts", this, &GraspConnect::setViaAttempts,
                             &GraspConnect::getViaAttempts, "0:1:1000");
  declareParam<double>("uncurl", this, &GraspConnect::setUncurl, &GraspConnect::getUncurl,
                       "0.:0.05:1.");
  declareParam<double>("retract", this, &GraspConnect::setRetract, &GraspConnect::getRetract,
                       "0.:0.05:1.");
  declareParam<double>("tuck", this, &GraspConnect::setTuck, &GraspConnect::getTuck, "0.:0.05:1.");
  declareParam<double>("range", this, &GraspConnect::setRange, &GraspConnect::getRange,
                       "0.:0.01:10000.");
}

double GraspConnect::checkedFraction(const char* name, double value) {
  if (!(value >= 0.0 && value <= 1.0)) {
    std::ostringstream message;
    message << name << " must be in [0, 1], got " << value;
    throw std::out_of_range(message.str());  // OMPL's param setter swallows invalid_argument
  }
  return value;
}

GraspConnect::~GraspConnect() {
  freeGoals();
}

void GraspConnect::setup() {
  ob::Planner::setup();
  continuum_ = dynamic_cast<const ContinuumStateSpace*>(si_->getStateSpace().get());
  sampler_ = si_->allocStateSampler();
  // The search phase's RRT-Connect, with a problem of its own (roots at the approach ends),
  // is made when a plan first needs it (search()): most plans end in the direct phase,
  // and its set-up (range, two nearest-neighbour trees) is code a fresh process would
  // otherwise run cold for nothing.
  search_.reset();
}

void GraspConnect::clear() {
  ob::Planner::clear();
  if (search_) search_->clear();
  freeGoals();
  last_phase_ = 0;
}

void GraspConnect::freeGoals() {
  for (auto& c : goals_) {
    si_->freeState(c.state);
    for (PreGrasp* pre : {&c.approach, &c.tucked}) {
      if (pre->state != nullptr) si_->freeState(pre->state);
    }
  }
  goals_.clear();
}

void GraspConnect::collectGoals(const ob::State* start) {
  freeGoals();
  const auto* goal = pdef_->getGoal()->as<ob::GoalSampleableRegion>();
  const auto* lazy = dynamic_cast<const GraspGoal*>(goal);
  if (lazy != nullptr && !lazy->evaluated()) {
    // A lazy grasp goal: order its slots by where they are; each is evaluated (admitted,
    // rated) only when the planner reaches it.
    for (size_t i = 0; i < lazy->slotCount(); ++i) {
      Candidate c;
      c.state = si_->cloneState(lazy->slotState(i));
      c.distance = si_->distance(start, c.state);
      c.slot = static_cast<long>(i);
      goals_.push_back(c);
    }
  } else {
    const unsigned int n = std::min(goal->maxSampleCount(), kMaxGoalSamples);
    for (unsigned int i = 0; i < n; ++i) {
      Candidate c;
      c.state = si_->allocState();
      // No validity check here: most goals are never tried, and a tried one is checked by
      // the first motion that ends on it (its wrap, or the straight motion).
      goal->sampleGoal(c.state);
      c.distance = si_->distance(start, c.state);
      c.usable = 1;
      goals_.push_back(c);
    }
  }
  std::stable_sort(goals_.begin(), goals_.end(),
                   [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
}

bool GraspConnect::usable(Candidate& c, bool decide) {
  if (c.usable == -1 || (decide && c.usable == 2)) {
    const auto* lazy = dynamic_cast<const GraspGoal*>(pdef_->getGoal().get());
    const auto slot = static_cast<size_t>(c.slot);
    GraspGoal::Membership m = GraspGoal::Membership::None;
    if (lazy != nullptr) {
      m = decide ? (lazy->member(slot) != nullptr ? GraspGoal::Membership::Member
                                                  : GraspGoal::Membership::None)
                 : lazy->membership(slot);
    }
    c.usable = m == GraspGoal::Membership::None ? 0 : m == GraspGoal::Membership::Member ? 1 : 2;
    if (c.usable != 0) si_->copyState(c.state, lazy->memberState(slot));
  }
  return c.usable == 1;
}

std::vector<size_t> GraspConnect::nearestUsable(size_t n) {
  // Force-closure members first; a member whose standing depends on whether any
  // force-closure grasp exists is decided only when too few others are found.
  std::vector<size_t> out;
  for (int pass = 0; pass < 2 && (n == 0 || out.size() < n); ++pass) {
    for (size_t i = 0; i < goals_.size() && (n == 0 || out.size() < n); ++i) {
      if (pass == 1 && goals_[i].usable != 2) continue;
      if (usable(goals_[i], pass == 1)) out.push_back(i);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool GraspConnect::preGraspIsValid(const Candidate& goal, PreGrasp& pre, double curl,
                                   double retract) {
  if (continuum_ == nullptr) return false;
  if (pre.valid < 0) {
    pre.state = si_->allocState();
    pre.valid =
        makePreGrasp(*continuum_, goal.state, curl, retract, pre.state) && si_->isValid(pre.state)
            ? 1
            : 0;
  }
  return pre.valid == 1;
}

bool GraspConnect::wrapIsFree(const Candidate& goal, PreGrasp& pre, double curl, double retract) {
  if (!preGraspIsValid(goal, pre, curl, retract)) return false;
  if (pre.wrap < 0) pre.wrap = certify(pre.state, goal.state) ? 1 : 0;
  return pre.wrap == 1;
}

bool GraspConnect::certify(const ob::State* from, const ob::State* to) const {
  std::pair<ob::State*, double> last_valid(nullptr, 0.0);
  return si_->getMotionValidator()->checkMotion(from, to, last_valid);
}

bool GraspConnect::approachIsFree(Candidate& goal) {
  return uncurl_ > 0.0 && wrapIsFree(goal, goal.approach, 1.0 - uncurl_, retract_);
}

bool GraspConnect::approachIsValid(Candidate& goal) {
  return uncurl_ > 0.0 && preGraspIsValid(goal, goal.approach, 1.0 - uncurl_, retract_);
}

const ob::State* GraspConnect::approachEnd(Candidate& goal) {
  return approachIsFree(goal) ? goal.approach.state : goal.state;
}

void GraspConnect::addSolution(std::vector<const ob::State*> states, const Candidate& goal) {
  if (states.back() == goal.approach.state || states.back() == goal.tucked.state) {
    states.push_back(goal.state);
  }
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const ob::State* s : states) path->append(s);
  pdef_->addSolutionPath(path, false, 0.0, getName());
}

ob::PlannerStatus GraspConnect::search(const ob::State* start,
                                       const ob::PlannerTerminationCondition& ptc) {
  // The goal tree grows from each goal's approach end; the end a path reaches says which
  // goal it serves.
  auto roots = std::make_shared<ob::GoalStates>(si_);
  const std::vector<size_t> members = nearestUsable(0);
  if (members.empty()) return ob::PlannerStatus::INVALID_GOAL;
  for (size_t i : members) {
    if (ptc) return ob::PlannerStatus::TIMEOUT;
    roots->addState(approachEnd(goals_[i]));
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si_);
  problem->addStartState(start);
  problem->setGoal(roots);
  if (!search_) {
    search_ = std::make_shared<og::RRTConnect>(si_);
    if (range_ > 0.0) search_->setRange(range_);
    search_->setName(getName() + ".search");
    search_->setup();
  }
  search_->clear();
  search_->setProblemDefinition(problem);
  const ob::PlannerStatus status = search_->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return status;
  auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  const ob::State* end = path.getState(path.getStateCount() - 1);
  size_t root = 0;
  double nearest = si_->distance(end, roots->getState(0));
  for (size_t i = 1; i < roots->getStateCount(); ++i) {
    const double d = si_->distance(end, roots->getState(static_cast<unsigned int>(i)));
    if (d < nearest) {
      nearest = d;
      root = i;
    }
  }
  std::vector<const ob::State*> states(path.getStates().begin(), path.getStates().end());
  const Candidate& goal = goals_[members[root]];
  // The tree holds a copy of the root: end on the candidate's own state.
  states.back() = goal.approach.wrap == 1 ? goal.approach.state : goal.state;
  addSolution(states, goal);
  return status;
}

bool GraspConnect::reachDirectly(const ob::State* start, Candidate& g, ob::State* tuck) {
  // Approach and wrap; straight; tuck, carry and wrap. In each route the motion most
  // likely to be blocked goes first, and the cheap wrap last.
  if (approachIsValid(g) && si_->checkMotion(start, g.approach.state) && approachIsFree(g)) {
    addSolution({start, g.approach.state}, g);
    return true;
  }
  if (si_->checkMotion(start, g.state)) {
    addSolution({start, g.state}, g);
    return true;
  }
  const double tucked_retract = kTuckedPreGrasp.retract;
  if (!(tuck_ > 0.0) || !preGraspIsValid(g, g.tucked, tuck_, tucked_retract)) return false;
  makeTuck(*continuum_, start, g.tucked.state, tuck);
  if (!si_->isValid(tuck) || !si_->checkMotion(tuck, g.tucked.state) ||
      !si_->checkMotion(start, tuck) || !wrapIsFree(g, g.tucked, tuck_, tucked_retract)) {
    return false;
  }
  addSolution({start, tuck, g.tucked.state}, g);
  return true;
}

ob::PlannerStatus GraspConnect::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  last_phase_ = 0;
  pis_.restart();  // every call plans from the problem's start, not a consumed one
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) return ob::PlannerStatus::INVALID_START;
  collectGoals(start);
  if (goals_.empty()) return ob::PlannerStatus::INVALID_GOAL;

  // 1. To the nearest goals (a lazy goal's slots are evaluated as they are reached).
  ob::State* tuck = si_->allocState();
  bool reached = false;
  size_t tried = 0;
  for (int round = 0; round < 2 && tried == 0 && !reached; ++round) {
    if (round == 1) {
      // No slot had a member: a lazy goal draws on before it is declared empty.
      const auto* lazy = dynamic_cast<const GraspGoal*>(pdef_->getGoal().get());
      if (lazy == nullptr || !lazy->anyMember()) break;
      collectGoals(start);
    }
    for (int pass = 0; pass < 2 && !reached; ++pass) {  // undecided members last
      for (size_t i = 0; i < goals_.size() && tried < direct_attempts_ && !ptc && !reached; ++i) {
        if (pass == 1 && goals_[i].usable != 2) continue;
        if (!usable(goals_[i], pass == 1)) continue;
        ++tried;
        reached = reachDirectly(start, goals_[i], tuck);
      }
    }
  }
  si_->freeState(tuck);
  if (reached) {
    last_phase_ = 1;
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

  // 2. One via configuration, near the midpoint towards one of the nearest goals.
  ob::State* via = si_->allocState();
  ob::State* mid = si_->allocState();
  const std::vector<size_t> near = nearestUsable(4);
  bool found = false;
  for (unsigned int k = 0; k < via_attempts_ && !near.empty() && !ptc && !found; ++k) {
    Candidate& g = goals_[near[k % near.size()]];
    const ob::State* end = approachEnd(g);
    si_->getStateSpace()->interpolate(start, end, 0.5, mid);
    const double spread = si_->distance(start, end) * (0.25 + 0.75 * (k + 1.0) / via_attempts_);
    sampler_->sampleUniformNear(via, mid, spread);
    si_->enforceBounds(via);
    if (si_->isValid(via) && si_->checkMotion(via, end) && si_->checkMotion(start, via)) {
      addSolution({start, via, end}, g);
      found = true;
    }
  }
  si_->freeState(via);
  si_->freeState(mid);
  if (found) {
    last_phase_ = 2;
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

  // 3. Bidirectional search to the approach ends.
  const ob::PlannerStatus status = search(start, ptc);
  if (status == ob::PlannerStatus::EXACT_SOLUTION) last_phase_ = 3;
  return status;
}

void GraspConnect::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (search_) search_->getPlannerData(data);
}

}  // namespace cgrasp
