#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Console.h>
#include <catch2/catch.hpp>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

using namespace cgrasp;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

using Allocator = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);
}  // namespace

TEST_CASE("every stock OMPL planner finds an exact free-space path in the continuum space") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const std::vector<std::pair<const char*, Allocator>> planners = {
      {"RRTConnect", make<og::RRTConnect>},
      {"RRT", make<og::RRT>},
      {"RRTstar", make<og::RRTstar>},
      {"InformedRRTstar", make<og::InformedRRTstar>},
      {"BITstar", make<og::BITstar>},
      {"ABITstar", make<og::ABITstar>},
      {"AITstar", make<og::AITstar>},
      {"PRM", make<og::PRM>},
      {"PRMstar", make<og::PRMstar>},
      {"LazyPRM", make<og::LazyPRM>},
      {"FMT", make<og::FMT>},
      {"KPIECE1", make<og::KPIECE1>},
      {"BKPIECE1", make<og::BKPIECE1>},
      {"LBKPIECE1", make<og::LBKPIECE1>},
      {"EST", make<og::EST>},
      {"BiEST", make<og::BiEST>},
      {"SBL", make<og::SBL>},
      {"STRIDE", make<og::STRIDE>},
      {"PDST", make<og::PDST>}};
  const Configuration start{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  const Configuration goal{{1.5, 3.7, 6.0}, {0.40, 0.42, 0.50}};
  for (const auto& [name, alloc] : planners) {
    SECTION(name) {
      auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
      og::SimpleSetup ss(space);
      ss.setStateValidityChecker([](const ob::State*) { return true; });
      ob::ScopedState<> s(space), g(space);
      space->setConfiguration(s.get(), start);
      space->setConfiguration(g.get(), goal);
      ss.setStartAndGoalStates(s, g, 1e-6);
      auto objective =
          std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
      objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
      ss.setOptimizationObjective(objective);
      ss.setPlanner(alloc(ss.getSpaceInformation()));
      const ob::PlannerStatus status = ss.solve(10.0);
      CHECK(status == ob::PlannerStatus::EXACT_SOLUTION);
      REQUIRE(ss.haveExactSolutionPath());
      const auto& path = ss.getSolutionPath();
      CHECK(space->distance(path.getState(0), s.get()) < 1e-12);
      CHECK(space->distance(path.getState(path.getStateCount() - 1), g.get()) <= 1e-6);
    }
  }
}
