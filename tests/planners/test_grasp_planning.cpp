#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/MotionBounds.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/planners/GraspConnect.h"
#include "cgrasp/planners/GraspPlanning.h"
#include "cgrasp/planners/SceneGenerator.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "support/Scenes.h"

using namespace cgrasp;

namespace {
const std::string kScenes = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/";

// Independent of the certified validator: dense samples along every segment, no more
// than 1 mm of backbone motion apart, must all be valid for the exact checker with the
// 1 mm target forgiveness the certificate allows (CONVENTIONS.md §6).
bool denselyValid(const Scene& scene, const std::vector<Configuration>& path) {
  const ExactPlanarChecker checker(scene);
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const int n = 1 + static_cast<int>(displacementBound(path[i], path[i + 1]) / 1e-3);
    for (int k = 0; k <= n; ++k) {
      const Configuration q = interpolate(path[i], path[i + 1], static_cast<double>(k) / n);
      const Margins m = checker.margins(q);
      if (!scene.arm.admits(q) || m.objects < -1e-9 || m.self < -1e-9 || m.target < -1e-3 - 1e-9) {
        return false;
      }
    }
  }
  return true;
}

// Section 3 of q lies on one of the grasp circles, checked by forward kinematics.
bool onGraspCircle(const PlanResult& r, const Configuration& q) {
  const auto tips = planarTips(q);
  for (const ObjectCircle& c : r.circles) {
    bool on = true;
    for (int k = 0; k <= 8; ++k) {
      const PlanarPose p = advance(tips[2], q.kappa[2], q.length[2] * k / 8.0);
      on = on && std::abs((p.point - c.center).norm() - c.radius) < 1e-8;
    }
    if (on) return true;
  }
  return false;
}

PlanResult planWith(GraspProblem& problem, const std::string& planner, double time) {
  PlanRequest request;
  request.planner = planner;
  request.time = time;
  return planGrasp(problem, request);
}

void checkResult(const Scene& scene, const PlanResult& r) {
  REQUIRE(r.status == PlanStatus::Exact);
  REQUIRE(r.path.size() >= 2);
  // The planner's own ends, before the snap: at the start and on a grasp circle, up to the
  // rounding that the snap removes.
  CHECK((r.planner_start.kappa - scene.start.kappa).cwiseAbs().maxCoeff() <= kMaxEndSnap);
  CHECK((r.planner_start.length - scene.start.length).cwiseAbs().maxCoeff() <= kMaxEndSnap);
  CHECK(onGraspCircle(r, r.planner_end));
  CHECK(r.end_snap <= kMaxEndSnap);
  CHECK((r.planner_end.kappa - r.path.back().kappa).cwiseAbs().maxCoeff() <= r.end_snap);
  CHECK(r.grasp_case >= 1);
  CHECK(r.grasp_case <= 10);
  // What is returned: exactly the start, exactly on the circle, densely valid.
  CHECK((r.path.front().kappa - scene.start.kappa).norm() == 0.0);
  CHECK(onGraspCircle(r, r.path.back()));
  CHECK(denselyValid(scene, r.path));
}
}  // namespace

TEST_CASE("the paper's operations are planned to a grasp, certified and densely valid") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const char* name : {"op1_grasp_lift.yaml", "op2_avoid_two.yaml", "op3_grasp_avoid.yaml"}) {
    INFO(name);
    const Scene scene = loadScene(kScenes + name);
    GraspProblem problem(scene);
    REQUIRE(problem.feasible());
    checkResult(scene, planGrasp(problem, PlanRequest{}));
  }
}

TEST_CASE("GraspConnect tucks, approaches and wraps past the obstacles of operation 2") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Scene scene = loadScene(kScenes + "op2_avoid_two.yaml");
  GraspProblem problem(scene);
  REQUIRE(problem.feasible());
  const auto& ss = problem.simpleSetup();
  auto planner = std::make_shared<GraspConnect>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  ss->setup();
  // Every straight approach, to a grasp or to its pre-grasp, sweeps section 3 through the
  // can; tucking section 3 in first clears it, with no search.
  REQUIRE(ss->solve(1.0) == ompl::base::PlannerStatus::EXACT_SOLUTION);
  CHECK(planner->lastPhase() == 1);
  std::vector<Configuration> path;
  for (const ompl::base::State* s : ss->getSolutionPath().getStates()) {
    path.push_back(problem.space()->configuration(s));
  }
  REQUIRE(path.size() == 4);
  // start -> tuck and pre-grasp -> grasp move section 3 alone; the middle motion carries
  // the tucked section 3 (at its shortest) to the grasp's proximal sections.
  for (size_t k : {size_t{0}, size_t{2}}) {
    CHECK((path[k].kappa.head(2) - path[k + 1].kappa.head(2)).norm() == 0.0);
    CHECK((path[k].length.head(2) - path[k + 1].length.head(2)).norm() == 0.0);
  }
  CHECK(path[1].length[2] == scene.arm.section(2).length.min);
  CHECK(denselyValid(scene, path));
  CHECK(problem.goal()->isSatisfied(ss->getSolutionPath().getStates().back()));
}

TEST_CASE("GraspConnect's search phase plans where the direct and via phases are off") {
  // The search's RRT-Connect is made only when a plan first reaches that phase; a planner
  // reused for a second problem keeps it, cleared.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(7);
  const Scene scene = loadScene(kScenes + "op2_avoid_two.yaml");
  GraspProblem problem(scene);
  REQUIRE(problem.feasible());
  const auto& ss = problem.simpleSetup();
  auto planner = std::make_shared<GraspConnect>(ss->getSpaceInformation());
  planner->setDirectAttempts(0);
  planner->setViaAttempts(0);
  ss->setPlanner(planner);
  for (int round = 0; round < 2; ++round) {
    INFO("round " << round);
    ss->clear();
    REQUIRE(ss->solve(5.0) == ompl::base::PlannerStatus::EXACT_SOLUTION);
    CHECK(planner->lastPhase() == 3);
    ompl::base::PlannerData data(ss->getSpaceInformation());
    planner->getPlannerData(data);
    CHECK(data.numVertices() > 2);  // the search trees
    std::vector<Configuration> path;
    for (const ompl::base::State* s : ss->getSolutionPath().getStates()) {
      path.push_back(problem.space()->configuration(s));
    }
    CHECK((path.front().kappa - scene.start.kappa).norm() +
              (path.front().length - scene.start.length).norm() <
          1e-9);
    CHECK(denselyValid(scene, path));
    CHECK(problem.goal()->isSatisfied(ss->getSolutionPath().getStates().back()));
  }
}

TEST_CASE("generated clutter scenes are feasible by construction and get planned") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  SceneGeneratorOptions options;
  options.seed = 11;
  const auto scenes = generateScenes(loadArm("octarm"), 12, options);
  REQUIRE(scenes.size() == 12);
  for (const auto& g : scenes) {
    INFO(g.scene.source);
    CHECK(g.scene.objects.size() >= 2);
    CHECK(g.scene.objects.size() <= 5);
    CHECK(denselyValid(g.scene, g.witness));  // the witness is a solution
    GraspProblem problem(g.scene);
    REQUIRE(problem.feasible());
    checkResult(g.scene, planGrasp(problem, PlanRequest{}));
  }
}

TEST_CASE("the generator is reproducible and its YAML reads back as the same scene") {
  SceneGeneratorOptions options;
  options.seed = 5;
  const Arm arm = loadArm("octarm");
  const auto a = generateScenes(arm, 3, options);
  const auto b = generateScenes(arm, 3, options);
  for (size_t k = 0; k < a.size(); ++k) {
    const std::string text = sceneToYaml(a[k].scene, "octarm", "");
    CHECK(text == sceneToYaml(b[k].scene, "octarm", ""));
    const Scene back = parseScene(text, "generated.yaml", ".");
    CHECK(sceneToYaml(back, "octarm", "") == text);
  }
}

TEST_CASE("stock planners plan the same problems through the same API") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Scene scene = loadScene(kScenes + "op3_grasp_avoid.yaml");
  GraspProblem problem(scene);
  for (const char* planner : {"RRTConnect", "BITstar", "KPIECE1"}) {
    INFO(planner);
    checkResult(scene, planWith(problem, planner, 10.0));
  }
}

TEST_CASE("BIT* survives a direct start-goal solution among several goals") {
  // Scene 25 of `cgrasp generate --seed 1 --obstacles 1-4`: stock BIT* of OMPL 1.5.2 prunes
  // the start and goal of its direct solution and segfaults (ompl/ompl#949); the registry's
  // BIT* and ABIT* start with graph pruning off (use_graph_pruning=0).
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Scene scene = parseScene(R"(arm: octarm
start: {kappa: [-0.7846573345, 3.658636292, 3.793074507], length: [0.4088246333, 0.4007891645, 0.386545977]}
wrap: 0.5
squeeze: 0
target: target
objects:
  - {id: target, polygon: [[-0.2003120001, 0.5383809355], [-0.3572733144, 0.5283473943], [-0.4177736901, 0.4718592742], [-0.4314374158, 0.3464452932], [-0.2871639656, 0.2366077531], [-0.19798087, 0.2638424358], [-0.1039127576, 0.3774008791]]}
  - {id: obstacle1, polygon: [[0.479612803, 0.5014193478], [0.4990916289, 0.4493588903], [0.5511520864, 0.4688377161], [0.5316732606, 0.5208981737]]})",
                                 "clutter_025.yaml", ".");
  GraspProblem problem(scene);
  REQUIRE(problem.feasible());
  for (const char* planner : {"BITstar", "ABITstar"}) {
    INFO(planner);
    checkResult(scene, planWith(problem, planner, 0.2));
  }
}

TEST_CASE("RAMP plans to a grasp in the paper's operations and lightly cluttered scenes") {
  // Operations 2 and 3 need section 3 tucked past the can: RAMP's wrap seeds give it
  // that (without them it solved 32 % and 38 % of runs within 1 s). RAMP stops on
  // generation counts, so the limit only ends a failed run: generous for loaded sanitizer
  // builds (a successful run takes milliseconds).
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const char* name : {"op2_avoid_two.yaml", "op3_grasp_avoid.yaml"}) {
    const Scene scene = loadScene(kScenes + name);
    GraspProblem problem(scene);
    for (int run = 0; run < 5; ++run) {
      INFO(name << " run " << run);
      checkResult(scene, planWith(problem, "RAMP", 20.0));
    }
  }
  std::vector<Scene> scenes{loadScene(kScenes + "op1_grasp_lift.yaml")};
  SceneGeneratorOptions options;
  options.seed = 2;
  options.max_obstacles = 2;
  for (auto& g : generateScenes(loadArm("octarm"), 3, options)) scenes.push_back(g.scene);
  for (const Scene& scene : scenes) {
    INFO(scene.source);
    GraspProblem problem(scene);
    checkResult(scene, planWith(problem, "RAMP", 10.0));
  }
}

TEST_CASE("simplification keeps the ends and never lengthens the path") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const Scene scene = loadScene(kScenes + "op2_avoid_two.yaml");
  GraspProblem problem(scene);
  PlanRequest raw;
  raw.planner = "RRT";
  raw.simplify = false;
  raw.time = 10.0;
  const PlanResult unsimplified = planGrasp(problem, raw);
  checkResult(scene, unsimplified);
  // Simplify that very path: same start, ends on a stored grasp, no longer, still valid.
  const ompl::base::SpaceInformationPtr& si = problem.simpleSetup()->getSpaceInformation();
  ompl::geometric::PathGeometric path(si);
  ompl::base::ScopedState<> state(problem.space());
  for (const Configuration& q : unsimplified.path) {
    problem.space()->setConfiguration(state.get(), q);
    path.append(state.get());
  }
  const double length_before = path.length();
  const SimplifyReport report = simplifyGraspPath(path, problem.goal().get());
  // Against lengths measured here, not the report's own arithmetic.
  CHECK(report.length_before == Approx(length_before));
  CHECK(path.length() <= length_before + 1e-12);
  CHECK(path.length() < 0.95 * length_before);  // an RRT path always has slack to lose
  CHECK(report.length_after == Approx(path.length()));
  std::vector<Configuration> simplified;
  for (size_t i = 0; i < path.getStateCount(); ++i) {
    simplified.push_back(problem.space()->configuration(path.getState(i)));
  }
  CHECK((simplified.front().kappa - scene.start.kappa).norm() < 1e-12);
  CHECK(problem.goal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  CHECK(verifyGraspPath(problem, simplified));
  CHECK(denselyValid(scene, simplified));
}

TEST_CASE("pulling waypoints shortens detours that vertex reduction keeps") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // GraspConnect's raw paths on generated clutter pass through pre-grasps and vias;
  // simplified with and without the pull, the pulled one is never longer and is shorter
  // where the scene leaves room.
  SceneGeneratorOptions options;
  options.seed = 5;
  int shorter = 0;
  for (const GeneratedScene& generated : generateScenes(loadArm("octarm"), 20, options)) {
    GraspProblem problem(generated.scene);
    if (!problem.feasible()) continue;
    PlanRequest raw;
    raw.simplify = false;
    const PlanResult planned = planGrasp(problem, raw);
    REQUIRE(planned.status == PlanStatus::Exact);
    const ompl::base::SpaceInformationPtr& si = problem.simpleSetup()->getSpaceInformation();
    double length[2] = {0.0, 0.0};
    for (unsigned int rounds : {0U, 3U}) {
      ompl::geometric::PathGeometric path(si);
      ompl::base::ScopedState<> state(problem.space());
      for (const Configuration& q : planned.path) {
        problem.space()->setConfiguration(state.get(), q);
        path.append(state.get());
      }
      SimplifyOptions o;
      o.pull_rounds = rounds;
      o.shortcut_attempts = 0;  // OMPL's random shortcuts would blur the comparison
      length[rounds == 0 ? 0 : 1] = simplifyGraspPath(path, problem.goal().get(), o).length_after;
      std::vector<Configuration> simplified;
      for (size_t i = 0; i < path.getStateCount(); ++i) {
        simplified.push_back(problem.space()->configuration(path.getState(i)));
      }
      CHECK(verifyGraspPath(problem, simplified));
    }
    CHECK(length[1] <= length[0] + 1e-12);
    if (length[1] < 0.99 * length[0]) ++shorter;
  }
  CHECK(shorter >= 3);
}

TEST_CASE("retargeting evaluates at most retarget_goals slots of a lazy goal per waypoint") {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // A lazy goal over operation 1's grasps whose admission rejects two of every three
  // draws (by a hash of the configuration, standing in for clutter): a rejected slot costs
  // its replacement draws and gives retargeting nothing, so it counts as a try. The path
  // runs to the member farthest from the start, so every other slot is nearer.
  const Scene scene = loadScene(kScenes + "op1_grasp_lift.yaml");
  GraspProblem problem(scene);
  const ompl::base::SpaceInformationPtr& si = problem.simpleSetup()->getSpaceInformation();
  GraspGoal::Options options;
  options.lazy = true;
  options.oversample = 2;
  options.fallback_oversample = 2;
  options.admit = [](const GraspConfiguration& g) {
    const double h = std::abs(std::sin(1e4 * (g.q.kappa.sum() + g.q.length.sum())));
    return h < 1.0 / 3.0;
  };
  ompl::base::ScopedState<> start(problem.space());
  problem.space()->setConfiguration(start.get(), scene.start);
  for (unsigned int tries : {1U, 2U, 4U}) {
    INFO("retarget_goals " << tries);
    GraspGoal goal(si, problem.graspSets(), options);
    std::vector<std::pair<double, size_t>> by_distance;
    for (size_t i = 0; i < goal.slotCount(); ++i) {
      by_distance.emplace_back(si->distance(start.get(), goal.slotState(i)), i);
    }
    std::sort(by_distance.rbegin(), by_distance.rend());
    const GraspGoal::Entry* far = nullptr;
    size_t far_slot = 0;
    for (const auto& [d, i] : by_distance) {
      if ((far = goal.member(i)) != nullptr) {
        far_slot = i;
        break;
      }
    }
    REQUIRE(far != nullptr);
    ompl::geometric::PathGeometric path(si, start.get(), goal.memberState(far_slot));
    SimplifyOptions o;
    o.retarget_goals = tries;
    o.pull_rounds = 0;
    o.shortcut_attempts = 0;
    const size_t before = goal.evaluatedCount();
    simplifyGraspPath(path, &goal, o);
    CHECK(goal.evaluatedCount() - before <= tries);
    // Whatever it ends on is a member: retargeting never leaves the goal.
    CHECK(goal.find(path.getState(path.getStateCount() - 1)) != nullptr);
  }
}

TEST_CASE("infeasible scenes are reported with a reason, not planned") {
  Scene far = loadScene(kScenes + "op1_grasp_lift.yaml");
  far.objects.front() = SceneObject::makeCircle("foam_box", {3.0, 3.0}, 0.15);
  GraspProblem unreachable(far);
  CHECK_FALSE(unreachable.feasible());
  CHECK_THAT(unreachable.reason(), Catch::Matchers::Contains("no grasping configuration"));
  const PlanResult r = planGrasp(unreachable, PlanRequest{});
  CHECK(r.status == PlanStatus::Infeasible);

  // Every grasp blocked: a wall of boxes around the target.
  const Scene walled = test::walledScene(loadScene(kScenes + "op1_grasp_lift.yaml"));
  GraspProblem blocked(walled);
  CHECK_FALSE(blocked.feasible());
  CHECK_THAT(blocked.reason(), Catch::Matchers::Contains("collides"));
  // The reason names what blocks the grasps: posts, each counted against the slots.
  CHECK_THAT(blocked.reason(), Catch::Matchers::Contains("spread configurations hit: post"));
}

namespace {
// A can alone on the table, where the OctArm reaches it (cases 4 grasp it on its circle).
Scene canScene(const Arm& arm) {
  Scene scene = loadScene(kScenes + "op1_grasp_lift.yaml");
  scene.arm = arm;
  scene.objects = {SceneObject::makeCircle("can", {-0.3, 0.42}, 0.12)};
  scene.target = "can";
  return scene;
}
}  // namespace

TEST_CASE("a can under a distal section thinner than the one before it is infeasible at once") {
  const Arm octarm = loadArm("octarm");
  const Scene scene = canScene(octarm);
  GraspProblem problem(scene);
  CHECK_FALSE(problem.feasible());
  CHECK(problem.goal() == nullptr);  // said before any grasp is sampled
  CHECK_THAT(problem.reason(), Catch::Matchers::Contains("section 2's tube (radius 0.035 m)"));
  CHECK(planGrasp(problem, PlanRequest{}).status == PlanStatus::Infeasible);
  // The claim, checked on the grasps themselves: every configuration the analysis offers
  // has section 2 pressing the step between the tube radii into the can.
  const ExactPlanarChecker checker(scene);
  const double step = octarm.section(1).radius - octarm.section(2).radius;
  int checked = 0;
  for (const auto& set : problem.graspSets()) {
    for (const auto& report : set.cases) {
      for (const auto& family : report.families) {
        for (const auto& g : family->enumerate(8)) {
          Evaluation e;
          checker.evaluate(g.q, &e);
          CHECK_FALSE(e.valid);
          CHECK(e.clearance == Approx(-step).margin(1e-6));
          ++checked;
        }
      }
    }
  }
  CHECK(checked > 0);
}

TEST_CASE("the same can is grasped by an arm whose last two tubes are alike") {
  const Arm octarm = loadArm("octarm");
  std::vector<SectionSpec> sections = octarm.sections();
  sections[1].radius = sections[2].radius;
  const Scene scene = canScene(Arm("octarm-even-tubes", sections));
  GraspProblem problem(scene);
  REQUIRE(problem.goal() != nullptr);
  const PlanResult r = planGrasp(problem, PlanRequest{});
  CHECK(r.status == PlanStatus::Exact);
  CHECK(denselyValid(scene, r.path));
}

TEST_CASE("no planned path is thrown away by its verification, over generated clutter") {
  // The scenes go through their YAML text as a user's do (`cgrasp generate` then `plan`):
  // rounded coordinates put grasps a hair from the target, where the two checkMotion
  // overloads once disagreed (2 % of runs failed verification).
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  SceneGeneratorOptions options;
  options.seed = 1;
  options.min_obstacles = 1;
  options.max_obstacles = 12;
  const Arm arm = loadArm("octarm");
  const auto scenes = generateScenes(arm, 70, options);
  int failures = 0;
  for (size_t k = 0; k < scenes.size(); ++k) {
    const Scene scene = parseScene(sceneToYaml(scenes[k].scene, "octarm", ""), "scene.yaml", ".");
    GraspProblem problem(scene);
    for (int run = 1; run <= 3; ++run) {  // the planners' random streams go on between runs
      const PlanResult r = planGrasp(problem, PlanRequest{});
      INFO("scene " << k << " run " << run << ": " << r.reason);
      CHECK(r.status == PlanStatus::Exact);
      failures += r.status != PlanStatus::Exact;
    }
  }
  CHECK(failures == 0);
}

TEST_CASE("both checkMotion overloads judge every motion alike") {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  SceneGeneratorOptions options;
  options.seed = 5;
  options.max_obstacles = 8;
  const auto scenes = generateScenes(loadArm("octarm"), 12, options);
  ompl::RNG rng(11);
  int disagreements = 0, valid = 0;
  for (const auto& generated : scenes) {
    GraspProblem problem(generated.scene);
    const auto si = problem.simpleSetup()->getSpaceInformation();
    ompl::base::ScopedState<> a(problem.space()), b(problem.space()), last(problem.space());
    const auto& goals = problem.goal()->entries();
    for (int trial = 0; trial < 60; ++trial) {
      // Motions into grasps (touching the target by design) and between random states.
      problem.space()->setConfiguration(a.get(), generated.witness.front());
      if (trial % 2 == 0 && !goals.empty()) {
        const auto& g = goals[static_cast<size_t>(rng.uniformInt(0, int(goals.size()) - 1))];
        problem.space()->setConfiguration(b.get(), g.grasp.q);
        if (trial % 4 == 0) problem.space()->interpolate(a.get(), b.get(), 0.7, a.get());
      } else {
        si->getStateSpace()->allocDefaultStateSampler()->sampleUniform(b.get());
      }
      if (!si->isValid(a.get())) continue;
      std::pair<ompl::base::State*, double> lv{last.get(), 0.0};
      const bool plain = si->checkMotion(a.get(), b.get());
      const bool with_last = si->getMotionValidator()->checkMotion(a.get(), b.get(), lv);
      disagreements += plain != with_last;
      valid += plain;
    }
  }
  CHECK(disagreements == 0);
  CHECK(valid > 0);
}
