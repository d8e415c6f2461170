#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/rrt/RRT.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <vector>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/PlannerRegistry.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

using namespace cgrasp;
using Catch::Matchers::Contains;

namespace {
ompl::base::SpaceInformationPtr spaceInformation() {
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([](const ompl::base::State*) { return true; });
  si->setup();
  return si;
}
}  // namespace

TEST_CASE("the registry allocates every planner it names, named as registered") {
  const auto si = spaceInformation();
  const auto names = PlannerRegistry::instance().names();
  CHECK(names.size() >= 38);
  for (const auto& name : names) {
    const auto planner = PlannerRegistry::instance().allocate(name, si);
    REQUIRE(planner != nullptr);
    CHECK(planner->getName() == name);
  }
}

TEST_CASE(
    "the registry lists sorted unique names and takes added planners that may replace stock ones") {
  const auto si = spaceInformation();
  auto& registry = PlannerRegistry::instance();
  auto names = registry.names();
  CHECK(std::is_sorted(names.begin(), names.end()));
  CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());
  CHECK(registry.contains("GraspConnect"));
  CHECK_FALSE(registry.contains("pSBL"));
  CHECK_FALSE(registry.contains("MyPlanner"));
  registry.add("MyPlanner", [](const ompl::base::SpaceInformationPtr& s) -> ompl::base::PlannerPtr {
    return std::make_shared<ompl::geometric::RRT>(s);
  });
  CHECK(registry.contains("MyPlanner"));
  names = registry.names();
  CHECK(std::count(names.begin(), names.end(), "MyPlanner") == 1);
  CHECK(std::is_sorted(names.begin(), names.end()));
  auto mine = registry.allocate("MyPlanner", si);
  CHECK(std::dynamic_pointer_cast<ompl::geometric::RRT>(mine) != nullptr);
  CHECK(mine->getName() == "MyPlanner");
  // Added under a stock name, it replaces the stock planner (and the name is not listed twice).
  CHECK(std::dynamic_pointer_cast<ompl::geometric::RRT>(registry.allocate("EST", si)) == nullptr);
  registry.add("EST", [](const ompl::base::SpaceInformationPtr& s) -> ompl::base::PlannerPtr {
    return std::make_shared<ompl::geometric::RRT>(s);
  });
  CHECK(std::dynamic_pointer_cast<ompl::geometric::RRT>(registry.allocate("EST", si)) != nullptr);
  names = registry.names();
  CHECK(std::count(names.begin(), names.end(), "EST") == 1);
  registry.add("EST", [](const ompl::base::SpaceInformationPtr& s) -> ompl::base::PlannerPtr {
    return std::make_shared<ompl::geometric::EST>(s);
  });  // as it was, for the tests after this one
}

TEST_CASE("planner parameters are set by name and checked") {
  const auto si = spaceInformation();
  auto planner = PlannerRegistry::instance().allocate("RRTConnect", si, {{"range", "0.25"}});
  CHECK(planner->params().getParam("range")->getValue() == "0.25");
  auto ramp = PlannerRegistry::instance().allocate("RAMP", si,
                                                   parsePlannerParameters({"population_size=6"}));
  CHECK(ramp->params().getParam("population_size")->getValue() == "6");
  CHECK_THROWS_WITH(PlannerRegistry::instance().allocate("RRTConnect", si, {{"rnage", "0.2"}}),
                    Contains("rnage") && Contains("range"));
  CHECK_THROWS_WITH(PlannerRegistry::instance().allocate("RRTConnect", si, {{"range", "nan"}}),
                    Contains("finite"));
  auto gc = PlannerRegistry::instance().allocate("GraspConnect", si, {{"tuck", "0.25"}});
  CHECK(gc->params().getParam("tuck")->getValue() == "0.25");
  for (const char* bad : {"1.5", "-0.1"}) {
    CHECK_THROWS_WITH(PlannerRegistry::instance().allocate("GraspConnect", si, {{"uncurl", bad}}),
                      Contains("uncurl") && Contains("[0, 1]") && Contains(bad));
  }
  // Values outside the range a planner declares: pRRT with no threads aborted in OMPL,
  // STRIDE of degree 0 failed an Eigen assertion, RAMP with no population crashed.
  const std::vector<std::array<const char*, 4>> outside = {
      {"pRRT", "thread_count", "0", "[1, 64]"},
      {"pRRT", "thread_count", "-1", "[1, 64]"},
      {"STRIDE", "degree", "0", "[2, 20]"},
      {"RAMP", "population_size", "0", "[2, 50]"},
      {"GraspConnect", "via_attempts", "1.5", "integer"},
      {"RRTstar", "goal_bias", "2", "[0, 1]"}};
  for (const auto& [name, key, value, range] : outside) {
    CHECK_THROWS_WITH(PlannerRegistry::instance().allocate(name, si, {{key, value}}),
                      Contains(name) && Contains(key) && Contains(range) && Contains(value));
  }
  CHECK(PlannerRegistry::instance()
            .allocate("pRRT", si, {{"thread_count", "2"}})
            ->params()
            .getParam("thread_count")
            ->getValue() == "2");
  CHECK_THROWS_WITH(PlannerRegistry::instance().allocate("NoSuchPlanner", si),
                    Contains("NoSuchPlanner"));
  CHECK_THROWS_AS(parsePlannerParameters({"range"}), InputError);
  CHECK_THROWS_AS(parsePlannerParameters({"=3"}), InputError);
}
