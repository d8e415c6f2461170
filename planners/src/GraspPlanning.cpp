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
  if (ok) ok = problem.goal()->isSatisfied(a);
  si->freeState(a);
  si->freeState(b);
  return ok;
}

PlanResult planGrasp(GraspProblem& problem, const PlanRequest& request) {
  PlanResult result;
  result.planner = request.planner;
  if (!problem.feasible()) {
    result.status = PlanStatus::Infeasible;
    result.reason = problem.reason();
    return result;
  }
  const og::SimpleSetupPtr& ss = problem.simpleSetup();
  ss->clear();
  ss->setPlanner(PlannerRegistry::instance().allocate(request.planner, ss->getSpaceInformation(),
                                                      request.parameters));
  // The inline timed condition avoids the helper thread SimpleSetup::solve(double) starts.
  Stopwatch stopwatch;
  const ob::PlannerStatus status = ss->solve(ob::timedPlannerTerminationCondition(request.time));
  result.timings.planning = stopwatch.seconds();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss->haveExactSolutionPath()) {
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
  // Report the ends exactly: the first state is the scene's start and the last a stored
  // grasping configuration; the planner's own ends differ by the rounding of the state
  // space's scaled coordinates at most. What is verified is what is returned.
  result.planner_start = result.path.front();
  result.planner_end = result.path.back();
  const ob::State* last = path.getState(path.getStateCount() - 1);
  const size_t goal_index = problem.goal()->nearestGoal(last);
  const auto& entry = problem.goal()->entries()[goal_index];
  result.path.front() = problem.scene().start;
  result.path.back() = entry.grasp.q;
  auto largestChange = [](const Configuration& a, const Configuration& b) {
    return std::max({(a.kappa - b.kappa).cwiseAbs().maxCoeff(),
                     (a.length - b.length).cwiseAbs().maxCoeff(),
                     (a.phi - b.phi).cwiseAbs().maxCoeff()});
  };
  result.end_snap = std::max(largestChange(result.planner_start, result.path.front()),
                             largestChange(result.planner_end, result.path.back()));
  stopwatch.restart();
  const bool verified = result.end_snap <= kMaxEndSnap && verifyGraspPath(problem, result.path);
  result.timings.verification = stopwatch.seconds();
  if (!verified) {
    result.status = PlanStatus::Failed;
    result.reason = result.end_snap > kMaxEndSnap
                        ? "the planner's path does not end on a stored grasp"
                        : "the path failed verification";
    result.path.clear();
    return result;
  }
  result.grasp_case = entry.grasp.grasp_case;
  result.circles = problem.graspSets()[static_cast<size_t>(entry.set_index)].circles;
  result.force_closure = entry.rating.force_closure;
  result.quality = entry.rating.quality;
  result.length = path.length();
  result.status = PlanStatus::Exact;
  return result;
}

}  // namespace cgrasp
