#include "cgrasp/planners/GraspConnect.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// Goal regions with huge or unbounded sample counts (lazy samplers) are read this far.
constexpr unsigned int kMaxGoalSamples = 1024;
}  // namespace

GraspConnect::GraspConnect(const ob::SpaceInformationPtr& si)
    : ob::Planner(si, "GraspConnect"), search_(std::make_shared<og::RRTConnect>(si)) {
  specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
  specs_.directed = true;
  declareParam<unsigned int>("direct_attempts", this, &GraspConnect::setDirectAttempts,
                             &GraspConnect::getDirectAttempts, "0:1:1000");
  declareParam<unsigned int>("via_attempts", this, &GraspConnect::setViaAttempts,
                             &GraspConnect::getViaAttempts, "0:1:1000");
  declareParam<double>("range", this, &GraspConnect::setRange, &GraspConnect::getRange,
                       "0.:0.01:10000.");
}

GraspConnect::~GraspConnect() {
  freeGoals();
}

void GraspConnect::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  search_->setProblemDefinition(pdef);
}

void GraspConnect::setup() {
  ob::Planner::setup();
  sampler_ = si_->allocStateSampler();
  if (range_ > 0.0) search_->setRange(range_);
  search_->setName(getName() + ".search");
  search_->setup();
}

void GraspConnect::clear() {
  ob::Planner::clear();
  search_->clear();
  freeGoals();
  last_phase_ = 0;
}

void GraspConnect::freeGoals() {
  for (auto& c : goals_) si_->freeState(c.state);
  goals_.clear();
}

void GraspConnect::collectGoals(const ob::State* start) {
  freeGoals();
  const auto* goal = pdef_->getGoal()->as<ob::GoalSampleableRegion>();
  const unsigned int n = std::min(goal->maxSampleCount(), kMaxGoalSamples);
  for (unsigned int i = 0; i < n; ++i) {
    ob::State* g = si_->allocState();
    // No validity check here: every motion check starts with its end state, so an
    // invalid goal costs no more than it would up front.
    goal->sampleGoal(g);
    goals_.push_back({g, si_->distance(start, g)});
  }
  std::sort(goals_.begin(), goals_.end(),
            [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
}

void GraspConnect::addSolution(const std::vector<const ob::State*>& states) {
  auto path = std::make_shared<og::PathGeometric>(si_);
  for (const ob::State* s : states) path->append(s);
  pdef_->addSolutionPath(path, false, 0.0, getName());
}

ob::PlannerStatus GraspConnect::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  last_phase_ = 0;
  pis_.restart();  // every call plans from the problem's start, not a consumed one
  const ob::State* start = pis_.nextStart();
  if (start == nullptr) return ob::PlannerStatus::INVALID_START;
  collectGoals(start);
  if (goals_.empty()) return ob::PlannerStatus::INVALID_GOAL;

  // 1. Straight to the nearest goals.
  const size_t direct = std::min<size_t>(direct_attempts_, goals_.size());
  for (size_t i = 0; i < direct && !ptc; ++i) {
    if (si_->checkMotion(start, goals_[i].state)) {
      addSolution({start, goals_[i].state});
      last_phase_ = 1;
      return ob::PlannerStatus::EXACT_SOLUTION;
    }
  }

  // 2. One via configuration, near the midpoint towards one of the nearest goals.
  ob::State* via = si_->allocState();
  ob::State* mid = si_->allocState();
  const size_t near = std::max<size_t>(1, std::min<size_t>(4, goals_.size()));
  for (unsigned int k = 0; k < via_attempts_ && !ptc; ++k) {
    const Candidate& g = goals_[k % near];
    si_->getStateSpace()->interpolate(start, g.state, 0.5, mid);
    sampler_->sampleUniformNear(via, mid, g.distance * (0.25 + 0.75 * (k + 1.0) / via_attempts_));
    si_->enforceBounds(via);
    if (!si_->isValid(via) || !si_->checkMotion(via, g.state) || !si_->checkMotion(start, via)) {
      continue;
    }
    addSolution({start, via, g.state});
    si_->freeState(via);
    si_->freeState(mid);
    last_phase_ = 2;
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  si_->freeState(via);
  si_->freeState(mid);

  // 3. Bidirectional search; RRT-Connect draws its goal roots from the same region.
  const ob::PlannerStatus status = search_->solve(ptc);
  if (status == ob::PlannerStatus::EXACT_SOLUTION) last_phase_ = 3;
  return status;
}

void GraspConnect::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  search_->getPlannerData(data);
}

}  // namespace cgrasp
