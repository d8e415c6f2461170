#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>
#include <thread>

#include "GraspCheck.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/goals/GraspGoal.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

using namespace cgrasp;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using V = Eigen::Vector2d;

namespace {

// A reachable object circle: the one a case-1 configuration wraps (several cases feasible).
GraspSet freeSpaceProblem(const Arm& arm) {
  const Configuration q{{-1.0, 3.5, -4.0}, {0.35, 0.35, 0.50}};
  const auto tips = planarTips(q);
  GraspOptions o;
  o.wrap = 0.5;
  return solveGrasps(arm, ObjectCircle{test::centreOf(tips[2], q.kappa[2]), 0.25}, o);
}

template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

void planTo(ob::PlannerPtr (*alloc)(const ob::SpaceInformationPtr&)) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Arm arm = loadArm("octarm");
  const GraspSet set = freeSpaceProblem(arm);
  REQUIRE(set.anyFeasible());
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  ob::ScopedState<> start(space);
  space->setConfiguration(start.get(), Configuration{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}});
  ss.setStartState(start);
  GraspGoal::Options go;
  go.count = 32;
  auto goal = std::make_shared<GraspGoal>(ss.getSpaceInformation(), std::vector<GraspSet>{set}, go);
  ss.setGoal(goal);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
  objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss.setOptimizationObjective(objective);
  ss.setPlanner(alloc(ss.getSpaceInformation()));
  const ob::PlannerStatus status = ss.solve(20.0);
  REQUIRE(status == ob::PlannerStatus::EXACT_SOLUTION);
  REQUIRE(ss.haveExactSolutionPath());
  const auto& path = ss.getSolutionPath();
  CHECK(space->distance(path.getState(0), start.get()) < 1e-12);
  const ob::State* last = path.getState(path.getStateCount() - 1);
  CHECK(goal->isSatisfied(last));
  const int grasp_case = goal->caseOf(last);
  CHECK(grasp_case >= 1);
  CHECK(grasp_case <= 6);
  CHECK(set.report(grasp_case).feasible);
  const Configuration q = space->configuration(last);
  GraspConfiguration g = goal->entries()[goal->nearestGoal(last)].grasp;
  g.q = q;  // re-check the state the planner ended on, not the stored copy
  const auto tips = planarTips(q);
  for (int i = 0; i < 4; ++i) g.points[static_cast<size_t>(i)] = tips[static_cast<size_t>(i)].point;
  test::requireGrasp(arm, set.circles, set.wrap, g);
}

}  // namespace

TEST_CASE("GraspGoal stores a finite spread of goals and answers consistently") {
  const Arm arm = loadArm("octarm");
  // Two object circles: the case-1 one and the one a case-5 configuration wraps.
  const Configuration q5{{-1.0, 3.5, 3.5}, {0.35, 0.40, 0.50}};
  GraspOptions o;
  o.wrap = 0.5;
  const std::vector<GraspSet> sets{
      freeSpaceProblem(arm),
      solveGrasps(arm, ObjectCircle{test::centreOf(planarTips(q5)[1], 3.5), 1.0 / 3.5}, o)};
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setup();
  GraspGoal::Options go;
  go.count = 40;
  GraspGoal goal(si, sets, go);
  int feasible = 0;
  for (const auto& set : sets) {
    for (const auto& c : set.cases) feasible += c.feasible ? 1 : 0;
  }
  REQUIRE(feasible >= 2);
  REQUIRE(sets[1].report(5).feasible);
  CHECK(goal.maxSampleCount() == goal.entries().size());
  CHECK(goal.maxSampleCount() >= 2);
  CHECK(goal.maxSampleCount() <= 40 + 8);
  std::set<std::pair<int, int>> cases;
  for (const auto& e : goal.entries()) {
    cases.insert({e.set_index, e.grasp.grasp_case});
    const GraspSet& set = sets[static_cast<size_t>(e.set_index)];
    test::requireGrasp(arm, set.circles, set.wrap, e.grasp);
  }
  CHECK(static_cast<int>(cases.size()) == feasible);  // every feasible case is represented
  // Deterministic for a seed.
  GraspGoal again(si, sets, go);
  REQUIRE(again.entries().size() == goal.entries().size());
  for (size_t i = 0; i < goal.entries().size(); ++i) {
    CHECK(space->distance(goal.goalState(i), again.goalState(i)) == 0.0);
  }
  // distanceGoal is the exact distance to the stored set; isSatisfied agrees with it.
  ob::ScopedState<> s(space);
  std::mt19937 rng(2);
  auto sampler = space->allocDefaultStateSampler();
  for (int i = 0; i < 200; ++i) {
    sampler->sampleUniform(s.get());
    double d = 0.0;
    const bool sat = goal.isSatisfied(s.get(), &d);
    double brute = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < goal.entries().size(); ++k)
      brute = std::min(brute, space->distance(s.get(), goal.goalState(k)));
    CHECK(d == brute);
    CHECK(sat == (d <= goal.getThreshold()));
    CHECK(goal.caseOf(s.get()) ==
          (sat ? goal.entries()[goal.nearestGoal(s.get())].grasp.grasp_case : 0));
  }
  for (size_t k = 0; k < goal.entries().size(); ++k) {
    CHECK(goal.isSatisfied(goal.goalState(k)));
    CHECK(goal.caseOf(goal.goalState(k)) == goal.entries()[k].grasp.grasp_case);
  }
  // sampleGoal round-robins over the set from several threads without tearing.
  std::vector<std::thread> threads;
  std::atomic<int> bad{0};
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&]() {
      ob::State* st = si->allocState();
      for (int i = 0; i < 500; ++i) {
        goal.sampleGoal(st);
        if (!goal.isSatisfied(st)) ++bad;
      }
      si->freeState(st);
    });
  }
  for (auto& t : threads) t.join();
  CHECK(bad == 0);
  // No feasible case: refused.
  const GraspSet none = solveGrasps(arm, ObjectCircle{V(3.0, 3.0), 0.2});
  CHECK_THROWS_AS(GraspGoal(si, {none}, go), InputError);
}

TEST_CASE("GraspGoal with RRTConnect") {
  planTo(make<og::RRTConnect>);
}
TEST_CASE("GraspGoal with BITstar") {
  planTo(make<og::BITstar>);
}
TEST_CASE("GraspGoal with PRM") {
  planTo(make<og::PRM>);
}
TEST_CASE("GraspGoal with FMT") {
  planTo(make<og::FMT>);
}
TEST_CASE("GraspGoal with RRTstar") {
  planTo(make<og::RRTstar>);
}
TEST_CASE("GraspGoal with KPIECE1") {
  planTo(make<og::KPIECE1>);
}

TEST_CASE("an admission filter keeps only accepted grasps, spread over the cases it accepts") {
  const Arm arm = loadArm("octarm");
  const GraspSet set = freeSpaceProblem(arm);
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  GraspGoal::Options all;
  all.count = 48;
  const GraspGoal unfiltered(si, {set}, all);
  // Admit the grasps whose first section bends less than the median one.
  std::vector<double> kappa1;
  for (const auto& e : unfiltered.entries()) kappa1.push_back(e.grasp.q.kappa[0]);
  std::nth_element(kappa1.begin(), kappa1.begin() + static_cast<long>(kappa1.size() / 2),
                   kappa1.end());
  const double median = kappa1[kappa1.size() / 2];
  GraspGoal::Options filtered = all;
  filtered.admit = [median](const GraspConfiguration& g) { return g.q.kappa[0] < median; };
  const GraspGoal goal(si, {set}, filtered);
  REQUIRE_FALSE(goal.entries().empty());
  for (const auto& e : goal.entries()) CHECK(e.grasp.q.kappa[0] < median);
  CHECK(goal.maxSampleCount() == goal.entries().size());

  GraspGoal::Options none = all;
  none.admit = [](const GraspConfiguration&) { return false; };
  CHECK_THROWS_AS(GraspGoal(si, {set}, none), InputError);
}

TEST_CASE("GraspGoal: prefers force-closure grasps, best first, and falls back") {
  const Arm arm = loadArm("octarm");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  const GraspSet set = freeSpaceProblem(arm);
  GraspGoal::Options plain;
  plain.count = 32;
  const GraspGoal reference(si, {set}, plain);
  const size_t n = reference.entries().size();
  REQUIRE(n >= 4);
  std::vector<double> s3;
  for (const auto& e : reference.entries()) s3.push_back(e.grasp.q.length[2]);
  std::sort(s3.begin(), s3.end());
  const double median = s3[n / 2];
  // A made-up rating: force closure above the median length, quality the length itself.
  GraspGoal::Options rated = plain;
  rated.rate = [median](const GraspConfiguration& g) {
    const bool fc = g.q.length[2] > median;
    return GraspRating{fc, fc ? g.q.length[2] : 0.0};
  };
  const GraspGoal preferred(si, {set}, rated);
  CHECK(preferred.admittedCount() == n);
  REQUIRE(preferred.forceClosureCount() > 0);
  CHECK(preferred.entries().size() == preferred.forceClosureCount());
  CHECK(preferred.maxSampleCount() == preferred.entries().size());
  for (size_t i = 0; i < preferred.entries().size(); ++i) {
    CHECK(preferred.entries()[i].rating.force_closure);
    CHECK(preferred.entries()[i].grasp.q.length[2] > median);
    if (i > 0)
      CHECK(preferred.entries()[i - 1].rating.quality >= preferred.entries()[i].rating.quality);
  }
  // sampleGoal's round-robin starts with the best.
  ob::ScopedState<> st(space);
  preferred.sampleGoal(st.get());
  CHECK(si->distance(st.get(), preferred.goalState(0)) == 0.0);

  GraspGoal::Options off = rated;
  off.prefer_force_closure = false;
  const GraspGoal all(si, {set}, off);
  CHECK(all.entries().size() == n);
  CHECK(all.forceClosureCount() == preferred.forceClosureCount());

  // None force closure: every admitted grasp is kept.
  GraspGoal::Options never = plain;
  never.rate = [](const GraspConfiguration&) { return GraspRating{}; };
  const GraspGoal fallback(si, {set}, never);
  CHECK(fallback.entries().size() == n);
  CHECK(fallback.forceClosureCount() == 0);
}

TEST_CASE("a lazy GraspGoal is the eager one, evaluated on demand from several threads") {
  const Arm arm = loadArm("octarm");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  const GraspSet set = freeSpaceProblem(arm);
  GraspGoal::Options options;
  options.count = 48;
  // Reject about half, so that slots fall back on replacement draws, and rate by length.
  options.admit = [](const GraspConfiguration& g) { return g.q.length[0] < 0.37; };
  options.rate = [](const GraspConfiguration& g) {
    const bool fc = g.q.length[2] > 0.5;
    return GraspRating{fc, fc ? g.q.length[2] : 0.0};
  };
  const GraspGoal eager(si, {set}, options);
  GraspGoal::Options lazy_options = options;
  lazy_options.lazy = true;
  const GraspGoal lazy(si, {set}, lazy_options);
  CHECK(lazy.evaluatedCount() == 0);  // nothing admitted or rated at construction
  CHECK_FALSE(lazy.evaluated());

  // Four threads take the slots in different orders, look members up and sample.
  std::atomic<int> bad{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t]() {
      ob::State* st = si->allocState();
      const size_t n = lazy.slotCount();
      for (size_t k = 0; k < n; ++k) {
        const size_t i = (k * (2 * t + 1) + static_cast<size_t>(t)) % n;
        if (const GraspGoal::Entry* e = lazy.member(i)) {
          if (!options.admit(e->grasp) || !e->rating.force_closure) ++bad;
          if (lazy.find(lazy.memberState(i)) != e) ++bad;
        }
      }
      for (int k = 0; k < 200; ++k) {
        lazy.sampleGoal(st);
        const GraspGoal::Entry* e = lazy.find(st);
        if (e == nullptr || !options.admit(e->grasp)) ++bad;
      }
      si->freeState(st);
    });
  }
  for (auto& th : threads) th.join();
  CHECK(bad == 0);
  // The same set, in the same order, with the same honest, finite count.
  REQUIRE(lazy.evaluated());
  REQUIRE(lazy.entries().size() == eager.entries().size());
  CHECK(lazy.maxSampleCount() == eager.maxSampleCount());
  CHECK(lazy.maxSampleCount() <= lazy.slotCount());
  CHECK(lazy.admittedCount() == eager.admittedCount());
  CHECK(lazy.forceClosureCount() == eager.forceClosureCount());
  REQUIRE(eager.forceClosureCount() > 0);
  REQUIRE(eager.forceClosureCount() < eager.admittedCount());
  for (size_t i = 0; i < eager.entries().size(); ++i) {
    CHECK(space->distance(lazy.goalState(i), eager.goalState(i)) == 0.0);
    CHECK(lazy.entries()[i].rating.quality == eager.entries()[i].rating.quality);
    CHECK(options.admit(lazy.entries()[i].grasp));
    const GraspSet& s = set;
    test::requireGrasp(arm, s.circles, s.wrap, lazy.entries()[i].grasp);
  }

  // Every grasp rejected: a lazy goal is built, and says it has no member.
  GraspGoal::Options none = lazy_options;
  none.admit = [](const GraspConfiguration&) { return false; };
  const GraspGoal empty(si, {set}, none);
  CHECK_FALSE(empty.anyMember());
  CHECK(empty.maxSampleCount() == 0);
  CHECK(empty.member(0) == nullptr);
}

TEST_CASE("readmit keeps only the verdicts it is told still hold") {
  const Arm arm = loadArm("octarm");
  auto space = std::make_shared<ContinuumStateSpace>(arm);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  const GraspSet set = freeSpaceProblem(arm);
  GraspGoal::Options options;
  options.count = 32;
  options.lazy = true;
  options.admit = [](const GraspConfiguration& g) { return g.q.length[0] < 0.37; };
  GraspGoal goal(si, {set}, options);
  const size_t before = goal.entries().size();
  // A new admission test; every verdict forgotten: the set is the new test's.
  auto admit = [](const GraspConfiguration& g) { return g.q.length[0] >= 0.37; };
  goal.readmit(admit, {});
  GraspGoal::Options fresh_options = options;
  fresh_options.admit = admit;
  const GraspGoal fresh(si, {set}, fresh_options);
  REQUIRE(goal.entries().size() == fresh.entries().size());
  for (size_t i = 0; i < fresh.entries().size(); ++i) {
    CHECK(space->distance(goal.goalState(i), fresh.goalState(i)) == 0.0);
  }
  CHECK(before > 0);
}
