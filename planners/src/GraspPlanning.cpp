#include "cgrasp/planners/GraspPlanning.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>

#include "cgrasp/common/Stopwatch.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Exact:
      return "exact";
    case PlanStatus::Infeasible:
      return "infeasible";
    case PlanStatus::Failed:
      break;
  }
  return "failed";
}

bool verifyGraspPath(const GraspProblem& problem, const std::vector<Configuration>& path) {
  if (path.empty() || !problem.goal()) return false;
  const ob::SpaceInformationPtr& si = problem.simpleSetup()->getSpaceInformation();
  const ContinuumStateSpace& space = *problem.space();
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  space.setConfiguration(a, path.front());
  bool ok = si->isValid(a) && problem.checker()->isValid(path.front());
  for (size_t i = 1; ok && i < path.size(); ++i) {
    space.setConfiguration(b, path[i]);
    ok = si->checkMotion(a, b);
    std::swap(a, b);
  }
  if (ok) ok = problem.goal()->find(a) != nullptr;
  si->freeState(a);
  si->freeState(b);
  return ok;
}

namespace {

// Fills the grasp fields of an exact result from the goal member the path ends on.
void describeGrasp(const GraspProblem& problem, const GraspGoal::Entry& entry, PlanResult* result) {
  result->grasp_case = entry.grasp.grasp_case;
  result->circles = problem.graspSets()[static_cast<size_t>(entry.set_index)].circles;
  result->force_closure = entry.rating.force_closure;
  result->quality = entry.rating.quality;
  result->status = PlanStatus::Exact;
}

double pathLength(const GraspProblem& problem, const std::vector<Configuration>& path) {
  const ContinuumStateSpace& space = *problem.space();
  ob::State* a = space.allocState();
  ob::State* b = space.allocState();
  double length = 0.0;
  space.setConfiguration(a, path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    space.setConfiguration(b, path[i]);
    length += space.distance(a, b);
    std::swap(a, b);
  }
  space.freeState(a);
  space.freeState(b);
  return length;
}

// The previous path from the new start, when it is still a valid plan.
bool reusePrevious(const GraspProblem& problem, const std::vector<Configuration>& previous,
                   PlanResult* result) {
  if (previous.size() < 2 || previous.front().sections() != problem.scene().start.sections())
    return false;
  std::vector<Configuration> path = previous;
  path.front() = problem.scene().start;
  if (!verifyGraspPath(problem, path)) return false;
  ob::State* end = problem.space()->allocState();
  problem.space()->setConfiguration(end, path.back());
  const GraspGoal::Entry* entry = problem.goal()->find(end);
  problem.space()->freeState(end);
  if (entry == nullptr) return false;
  result->path = std::move(path);
  result->planner_start = result->path.front();
  result->planner_end = result->path.back();
  result->reused = true;
  describeGrasp(problem, *entry, result);
  result->length = pathLength(problem, result->path);
  return true;
}
}  // namespace

PlanResult planGrasp(GraspProblem& problem, const PlanRequest& request) {
  PlanResult result;
  result.planner = request.planner;
  // Cheap infeasibility first (the start, the analysis); whether every grasp is blocked
  // is established only when planning fails (the goal is lazy).
  if (!problem.startValid() || !problem.goal()) {
    result.status = PlanStatus::Infeasible;
    result.reason = problem.reason();
    return result;
  }
  Stopwatch stopwatch;
  if (!request.previous.empty() && reusePrevious(problem, request.previous, &result)) {
    result.timings.verification = stopwatch.seconds();
    return result;
  }
  const og::SimpleSetupPtr& ss = problem.simpleSetup();
  ss->clear();
  ss->setPlanner(PlannerRegistry::instance().allocate(request.planner, ss->getSpaceInformation(),
                                                      request.parameters));
  // The inline timed condition avoids the helper thread SimpleSetup::solve(double) starts.
  stopwatch.restart();
  const ob::PlannerStatus status = ss->solve(ob::timedPlannerTerminationCondition(request.time));
  result.timings.planning = stopwatch.seconds();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss->haveExactSolutionPath()) {
    if (!problem.feasible()) {
      result.status = PlanStatus::Infeasible;
      result.reason = problem.reason();
      return result;
    }
    result.status = PlanStatus::Failed;
    result.reason = std::string("the planner returned '") + status.asString() + "' within " +
                    std::to_string(request.time) + " s";
    return result;
  }
  og::PathGeometric path = ss->getSolutionPath();
  stopwatch.restart();
  if (request.simplify) simplifyGraspPath(path, problem.goal().get(), request.simplification);
  result.timings.simplification = stopwatch.seconds();

  for (size_t i = 0; i < path.getStateCount(); ++i) {
    result.path.push_back(problem.space()->configuration(path.getState(i)));
  }
  // Report the ends exactly: the first state is the scene's start and the last a goal
  // grasping configuration; the planner's own ends differ by the rounding of the state
  // space's scaled coordinates at most. What is verified is what is returned.
  result.planner_start = result.path.front();
  result.planner_end = result.path.back();
  const ob::State* last = path.getState(path.getStateCount() - 1);
  const GraspGoal::Entry* entry = problem.goal()->find(last);
  result.path.front() = problem.scene().start;
  if (entry != nullptr) result.path.back() = entry->grasp.q;
  auto largestChange = [](const Configuration& a, const Configuration& b) {
    return std::max({(a.kappa - b.kappa).cwiseAbs().maxCoeff(),
                     (a.length - b.length).cwiseAbs().maxCoeff(),
                     (a.phi - b.phi).cwiseAbs().maxCoeff()});
  };
  result.end_snap = std::max(largestChange(result.planner_start, result.path.front()),
                             largestChange(result.planner_end, result.path.back()));
  stopwatch.restart();
  const bool verified =
      entry != nullptr && result.end_snap <= kMaxEndSnap && verifyGraspPath(problem, result.path);
  result.timings.verification = stopwatch.seconds();
  if (!verified) {
    result.status = PlanStatus::Failed;
    result.reason = entry == nullptr || result.end_snap > kMaxEndSnap
                        ? "the planner's path does not end on a stored grasp"
                        : "the path failed verification";
    result.path.clear();
    return result;
  }
  describeGrasp(problem, *entry, &result);
  result.length = pathLength(problem, result.path);
  return result;
}

}  // namespace cgrasp
