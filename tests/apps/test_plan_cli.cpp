// cgrasp plan: the grasp's force closure and quality, the goal's preference for
// force-closure grasps and --any-grasp (CONVENTIONS.md §10, docs/PLANNING.md).
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/CliRun.h"

using cgrasp::test::runCli;

namespace {
// A generated scene (cgrasp's generator, seed 1, scene 5) whose goal holds 4 force-closure
// grasps among 64 free ones: a pentagon wrapped by sections 2 and 3.
const char* const kScene = R"(arm: "octarm"
start: {kappa: [-0.7233109855, 3.595398833, 2.086806928], length: [0.3990714348, 0.3574442793, 0.5081687947]}
wrap: 0.5
squeeze: 0
target: "target"
objects:
  - {id: "target", polygon: [[-0.2776181455, 0.2998109623], [-0.3265615637, 0.399845799], [-0.4568665733, 0.403189109], [-0.4774879455, 0.2866214364], [-0.3654689691, 0.2365506259]]}
  - {id: "obstacle1", circle: {center: [0.4977195901, 0.08022630211], radius: 0.0619295175}}
)";

nlohmann::json plan(const std::string& args) {
  const auto r = runCli("plan " + args + " --json");
  REQUIRE(r.code == 0);
  return nlohmann::json::parse(r.out);
}
}  // namespace

TEST_CASE("cgrasp plan: prefers a force-closure grasp, and --any-grasp turns that off") {
  const std::string scene = cgrasp::test::writeTempFile("cgrasp_fc_scene", ".yaml", kScene);
  const auto preferred = plan("--scene " + scene + " --seed 1");
  CHECK(preferred["goal_grasps"]["free"] == 64);
  // A few of the 64 goal grasps are force closure (which ones depends on the goal's
  // spread, GraspGoal::Options::spread_per_slot).
  CHECK(preferred["goal_grasps"]["force_closure"] > 0);
  CHECK(preferred["goal_grasps"]["force_closure"] < 64);
  CHECK(preferred["goal_grasps"]["prefer_force_closure"] == true);
  CHECK(preferred["grasp"]["force_closure"] == true);
  CHECK(preferred["grasp"]["quality"].get<double>() > 0.0);

  const auto any = plan("--scene " + scene + " --seed 1 --any-grasp");
  CHECK(any["goal_grasps"]["prefer_force_closure"] == false);
  REQUIRE(any["grasp"]["force_closure"].is_boolean());
  REQUIRE(any["grasp"]["quality"].is_number());
  if (!any["grasp"]["force_closure"].get<bool>()) CHECK(any["grasp"]["quality"] == 0.0);

  const auto text = runCli("plan --scene " + scene + " --seed 1");
  CHECK(text.out.find("grasp: force closure, quality") != std::string::npos);
}

TEST_CASE("cgrasp plan: without a force-closure grasp it falls back to the others") {
  // The paper's operation 2 wraps its foam box a quarter turn without squeeze: no grasp
  // encloses it.
  const auto j = plan("--scene " + std::string(CGRASP_SOURCE_DIR) +
                      "/data/scenes/op2_avoid_two.yaml --seed 1");
  CHECK(j["status"] == "exact");
  CHECK(j["goal_grasps"]["force_closure"] == 0);
  CHECK(j["grasp"]["force_closure"] == false);
  CHECK(j["grasp"]["quality"] == 0.0);
}
