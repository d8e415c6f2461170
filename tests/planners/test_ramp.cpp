#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <atomic>
#include <catch2/catch.hpp>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/RAMP.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

using namespace cgrasp;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
// A configuration-space wall across the straight line between start and goal: states
// whose first section's curvature lies in a band are invalid unless section 3's
// curvature is beyond a threshold (above it, or below it when `pass_below`), so paths
// must detour through that corridor.
struct Wall {
  std::atomic<double> kappa_low{0.0};
  std::atomic<double> kappa_high{0.5};
  std::atomic<double> pass_kappa3{6.0};
  std::atomic<bool> pass_below{false};
};

struct Problem {
  std::shared_ptr<ContinuumStateSpace> space;
  std::unique_ptr<og::SimpleSetup> ss;
  std::shared_ptr<Wall> wall = std::make_shared<Wall>();
};

Problem makeProblem() {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  Problem p;
  p.space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  p.ss = std::make_unique<og::SimpleSetup>(p.space);
  auto space = p.space;
  auto wall = p.wall;
  p.ss->setStateValidityChecker([space, wall](const ob::State* s) {
    const double k1 = space->kappa(s, 0), k3 = space->kappa(s, 2);
    const bool in_corridor = wall->pass_below ? k3 < wall->pass_kappa3 : k3 > wall->pass_kappa3;
    return !(k1 > wall->kappa_low && k1 < wall->kappa_high && !in_corridor);
  });
  p.ss->getSpaceInformation()->setStateValidityCheckingResolution(0.001);
  ob::ScopedState<> start(p.space), goal(p.space);
  p.space->setConfiguration(start.get(), Configuration{{-1.5, 3.5, 0.0}, {0.30, 0.30, 0.40}});
  p.space->setConfiguration(goal.get(), Configuration{{2.0, 3.7, 2.0}, {0.40, 0.42, 0.50}});
  p.ss->setStartAndGoalStates(start, goal, 1e-9);
  p.ss->setPlanner(std::make_shared<RAMP>(p.ss->getSpaceInformation()));
  return p;
}

// RAMP ends on generation counts (a feasible member kept for improvement_generations, or the
// objective met), and the OMPL seed is fixed (test_seed.cpp), so each test's outcome does not
// depend on the clock. The time limit only ends a run that has failed, so it is generous:
// one re-solve here needs about 9,000 generations, 4 s under ASan, and on a loaded CI host
// it once ran out of a 30 s limit.
constexpr double kGenerous = 120.0;

bool denselyValid(const og::PathGeometric& path, const ob::SpaceInformationPtr& si) {
  og::PathGeometric copy(path);
  copy.interpolate(2000);
  for (size_t i = 0; i < copy.getStateCount(); ++i) {
    if (!si->isValid(copy.getState(i))) return false;
  }
  return true;
}
}  // namespace

TEST_CASE("RAMP reaches the goal directly in free space") {
  Problem p = makeProblem();
  p.wall->kappa_low = 10.0;  // no wall
  p.wall->kappa_high = 11.0;
  REQUIRE(p.ss->solve(kGenerous) == ob::PlannerStatus::EXACT_SOLUTION);
  // The straight seed is valid, so the answer is start -> goal with nothing between.
  const og::PathGeometric& path = p.ss->getSolutionPath();
  CHECK(path.getStateCount() == 2);
  const auto si = p.ss->getSpaceInformation();
  CHECK(si->distance(path.getState(0), p.ss->getProblemDefinition()->getStartState(0)) == 0.0);
  CHECK(p.ss->getProblemDefinition()->getGoal()->isSatisfied(path.getState(1)));
}

TEST_CASE("RAMP detours around a wall that blocks the straight motion") {
  Problem p = makeProblem();
  REQUIRE(p.ss->solve(kGenerous) == ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = p.ss->getSolutionPath();
  CHECK(path.getStateCount() >= 3);  // the straight motion is blocked
  CHECK(denselyValid(path, p.ss->getSpaceInformation()));
  auto* goal = p.ss->getProblemDefinition()->getGoal().get();
  CHECK(goal->isSatisfied(path.getState(path.getStateCount() - 1)));
}

TEST_CASE("RAMP adapts when the obstacle moves between planning cycles") {
  Problem p = makeProblem();
  auto planner = std::dynamic_pointer_cast<RAMP>(p.ss->getPlanner());
  REQUIRE(p.ss->solve(kGenerous) == ob::PlannerStatus::EXACT_SOLUTION);
  const auto generations_first = planner->generations();
  // The wall moves and widens, and its corridor flips to the other side: the old path,
  // which passed with section 3 curled (kappa3 > 6), now collides.
  p.wall->kappa_low = -0.5;
  p.wall->kappa_high = 1.5;
  p.wall->pass_kappa3 = -3.0;
  p.wall->pass_below = true;
  CHECK_FALSE(denselyValid(p.ss->getSolutionPath(), p.ss->getSpaceInformation()));
  p.ss->getProblemDefinition()->clearSolutionPaths();
  // Same planner, no clear(): the population carries over and is re-evaluated.
  const ob::PlannerStatus status = p.ss->getPlanner()->solve(kGenerous);
  REQUIRE(status == ob::PlannerStatus::EXACT_SOLUTION);
  const auto path = p.ss->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  CHECK(denselyValid(*path, p.ss->getSpaceInformation()));
  // Every member of the carried-over population went through the old corridor, which is
  // now blocked: the planner had to evolve further, not merely return an old member.
  CHECK(planner->generations() > generations_first);
}

TEST_CASE("RAMP re-anchors its population at a new start state") {
  Problem p = makeProblem();
  REQUIRE(p.ss->solve(kGenerous) == ob::PlannerStatus::EXACT_SOLUTION);
  ob::ScopedState<> next(p.space);
  p.space->setConfiguration(next.get(), Configuration{{-1.0, 3.5, 7.0}, {0.32, 0.31, 0.41}});
  p.ss->getProblemDefinition()->clearStartStates();
  p.ss->getProblemDefinition()->addStartState(next);
  p.ss->getProblemDefinition()->clearSolutionPaths();
  REQUIRE(p.ss->getPlanner()->solve(kGenerous) == ob::PlannerStatus::EXACT_SOLUTION);
  const auto path = p.ss->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  CHECK(p.space->distance(path->getState(0), next.get()) == 0.0);
  CHECK(denselyValid(*path, p.ss->getSpaceInformation()));
}

TEST_CASE("RAMP refuses a goal it cannot sample") {
  Problem p = makeProblem();
  struct Region : ob::GoalRegion {
    using ob::GoalRegion::GoalRegion;
    double distanceGoal(const ob::State*) const override { return 1.0; }
  };
  p.ss->setGoal(std::make_shared<Region>(p.ss->getSpaceInformation()));
  CHECK(p.ss->solve(0.5) == ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}
