// Replanning (issue 15): GraspProblem::update against a problem built afresh from the moved
// scene, the reuse of a previous path, and the lazy goal's "every grasp is blocked".
#include <ompl/util/Console.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/planners/GraspPlanning.h"
#include "cgrasp/planners/SceneGenerator.h"
#include "support/Scenes.h"

using namespace cgrasp;

namespace {

void shift(SceneObject& o, const Eigen::Vector2d& step) {
  o.center += step;
  for (auto& v : o.polygon) v += step;
}

// The two goals hold the same members in the same order.
void requireSameGoal(const GraspProblem& a, const GraspProblem& b) {
  REQUIRE((a.goal() == nullptr) == (b.goal() == nullptr));
  if (!a.goal()) return;
  const auto& x = a.goal()->entries();
  const auto& y = b.goal()->entries();
  REQUIRE(x.size() == y.size());
  for (size_t i = 0; i < x.size(); ++i) {
    CHECK(x[i].grasp.q.kappa == y[i].grasp.q.kappa);
    CHECK(x[i].grasp.q.length == y[i].grasp.q.length);
    CHECK(x[i].rating.force_closure == y[i].rating.force_closure);
  }
}

std::vector<Scene> suite(int count, std::uint64_t seed) {
  SceneGeneratorOptions options;
  options.seed = seed;
  options.min_obstacles = 1;
  options.max_obstacles = 12;
  std::vector<Scene> scenes;
  for (const auto& g : generateScenes(loadArm("octarm"), count, options)) {
    scenes.push_back(parseScene(sceneToYaml(g.scene, "octarm"), g.scene.source, "."));
  }
  return scenes;
}
}  // namespace

TEST_CASE("update() gives the problem a fresh GraspProblem builds from the moved scene") {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto scenes = suite(12, 5);
  int reused = 0, replanned = 0;
  for (size_t k = 0; k < scenes.size(); ++k) {
    const Scene& scene = scenes[k];
    INFO("scene " << k);
    GraspProblem problem(scene);
    const PlanResult first = planGrasp(problem, {});
    REQUIRE(first.status == PlanStatus::Exact);
    const int target = scene.targetIndex();
    const int obstacle = target == 0 ? 1 : 0;
    if (obstacle >= static_cast<int>(scene.objects.size())) continue;
    for (int move = 0; move < 3; ++move) {
      INFO("move " << move);
      Scene moved = scene;
      SceneObject& o = moved.objects[static_cast<size_t>(obstacle)];
      if (move == 0) {
        shift(o, {0.02, -0.01});  // a small move
      } else if (move == 1) {
        // Onto the previous path (where the tip is halfway along its first motion): the
        // path is blocked, grasps near it change their verdict.
        const Configuration mid = interpolate(first.path[0], first.path[1], 0.5);
        o = SceneObject::makeCircle(o.id, planarTips(mid)[3].point, 0.02);
        // ... and the start moves a little along the previous path.
        moved.start = interpolate(first.path[0], first.path[1], 0.05);
      } else {
        moved.objects.erase(moved.objects.begin() + obstacle);  // removed
      }
      GraspProblem updated(scene);
      updated.update(moved);
      problem.update(moved);  // after a plan: the goal had verdicts to keep or forget
      const GraspProblem reference(moved);
      REQUIRE(problem.startValid() == reference.startValid());
      CHECK(problem.feasible() == reference.feasible());
      CHECK(problem.reason() == reference.reason());
      requireSameGoal(problem, reference);
      requireSameGoal(updated, reference);
      if (!reference.startValid()) {
        problem.update(scene);
        continue;
      }
      PlanRequest request;
      request.previous = first.path;
      const PlanResult again = planGrasp(problem, request);
      CHECK(again.status == (reference.feasible() ? PlanStatus::Exact : PlanStatus::Infeasible));
      if (again.status == PlanStatus::Exact) {
        CHECK(verifyGraspPath(reference, again.path));
        CHECK(again.path.front().kappa == moved.start.kappa);
        CHECK(again.path.front().length == moved.start.length);
        reused += again.reused ? 1 : 0;
        replanned += again.reused ? 0 : 1;
      }
      const PlanResult plain = planGrasp(problem, {});
      CHECK(plain.status == again.status);
      if (plain.status == PlanStatus::Exact) {
        CHECK_FALSE(plain.reused);
        CHECK(verifyGraspPath(reference, plain.path));
      }
      problem.update(scene);  // back, for the next move
      requireSameGoal(problem, GraspProblem(scene));
    }
  }
  CHECK(reused > 0);     // a small move leaves most paths valid
  CHECK(replanned > 0);  // and a large one does not
}

TEST_CASE("update() rebuilds for a moved target, and setStart / moveObject are updates") {
  const auto scenes = suite(2, 9);
  const Scene& scene = scenes[0];
  GraspProblem problem(scene);
  Scene moved = scene;
  shift(moved.objects[static_cast<size_t>(moved.targetIndex())], {0.01, 0.0});
  const GraspProblemUpdate u = problem.update(moved);
  CHECK(u.rebuilt);
  requireSameGoal(problem, GraspProblem(moved));
  CHECK(problem.circles().enclosing.center.x() ==
        GraspProblem(moved).circles().enclosing.center.x());

  GraspProblem again(scene);
  const int obstacle = scene.targetIndex() == 0 ? 1 : 0;
  SceneObject o = scene.objects[static_cast<size_t>(obstacle)];
  shift(o, {0.0, 0.02});
  const GraspProblemUpdate m = again.moveObject(o.id, o);
  CHECK_FALSE(m.rebuilt);
  REQUIRE(m.changed_objects.size() == 1);
  CHECK(m.changed_objects[0] == o.id);
  CHECK(again.scene().objects[static_cast<size_t>(obstacle)].center == o.center);
  CHECK_THROWS(again.moveObject("no such object", o));
  const Configuration start = interpolate(scene.start, scene.arm.midConfiguration(), 0.01);
  again.setStart(start);
  CHECK(again.scene().start.kappa == start.kappa);
  Scene bad = scene;
  bad.wrap = 7.0;
  CHECK_THROWS(again.update(bad));  // invalid: the problem is unchanged
  CHECK(again.scene().wrap == scene.wrap);
}

TEST_CASE("every grasp blocked: the lazy goal gives the reason, and planGrasp says infeasible") {
  const Scene walled = test::walledScene(
      loadScene(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/op1_grasp_lift.yaml"));
  for (const char* planner : {"GraspConnect", "RRTConnect"}) {
    GraspProblem blocked(walled);
    PlanRequest request;
    request.planner = planner;
    const PlanResult r = planGrasp(blocked, request);
    CHECK(r.status == PlanStatus::Infeasible);
    CHECK_THAT(r.reason, Catch::Matchers::Contains("every grasping configuration of target"));
    CHECK_THAT(r.reason, Catch::Matchers::Contains("collides with the scene"));
    CHECK_FALSE(blocked.feasible());
    CHECK(blocked.reason() == r.reason);
  }
}

TEST_CASE("success is not reduced on a generated 1-12 obstacle suite") {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const auto scenes = suite(20, 21);
  int exact = 0;
  for (size_t k = 0; k < scenes.size(); ++k) {
    GraspProblem problem(scenes[k]);
    PlanRequest request;
    request.time = 30.0;  // generous: success, not speed (sanitizer builds are slow)
    const PlanResult r = planGrasp(problem, request);
    exact += r.status == PlanStatus::Exact ? 1 : 0;
    if (r.status == PlanStatus::Exact) {
      CHECK(verifyGraspPath(GraspProblem(scenes[k]), r.path));
    }
  }
  CHECK(exact == 20);  // each scene has a witness path (SceneGenerator.h)
}
