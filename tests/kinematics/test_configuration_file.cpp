#include <catch2/catch.hpp>
#include <string>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/ConfigurationFile.h"

using namespace cgrasp;
using Catch::Matchers::Contains;

namespace {
const char* const kStep = R"({"kappa": [1, 2, 3], "length": [0.3, 0.3, 0.4]})";

std::string errorOf(const std::string& json) {
  try {
    parseConfigurations(json, "plan.json", loadArm("octarm"));
  } catch (const InputError& e) {
    const std::string what = e.what();
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.rfind("plan.json: ", 0) == 0);
    return what;
  }
  FAIL("no error for: " << json);
  return {};
}
}  // namespace

TEST_CASE("a list of configurations and an exact plan's path both read") {
  const Arm arm = loadArm("octarm");
  const auto list = parseConfigurations(std::string("[") + kStep + ", " + kStep + "]", "p", arm);
  REQUIRE(list.size() == 2);
  CHECK(list[1].kappa[2] == 3.0);
  CHECK(list[1].length[2] == 0.4);
  const auto plan = parseConfigurations(
      std::string(R"({"status": "exact", "planner": "GraspConnect", "path": [)") + kStep + "]}",
      "p", arm);
  REQUIRE(plan.size() == 1);
  CHECK(plan[0].kappa[1] == 2.0);
  // The status is optional: a hand-written {"path": [...]} is a path.
  CHECK(parseConfigurations(std::string(R"({"path": [)") + kStep + "]}", "p", arm).size() == 1);
}

TEST_CASE("a plan that is not exact, a plan without a path and a key given twice are refused") {
  // A failed or infeasible plan was followed when someone had put a path into it.
  CHECK_THAT(errorOf(std::string(R"({"status": "failed", "path": [)") + kStep + "]}"),
             Contains("status") && Contains("\"failed\"") && Contains("not \"exact\""));
  CHECK_THAT(errorOf(R"({"status": "infeasible", "reason": "blocked"})"),
             Contains("\"infeasible\""));
  CHECK_THAT(errorOf(R"({"status": "exact"})"), Contains("path: missing"));
  // nlohmann keeps the last of two equal keys: the first value was dropped unread.
  CHECK_THAT(errorOf(R"([{"kappa": [1, 2, 3], "kappa": [0, 0, 0], "length": [0.3, 0.3, 0.4]}])"),
             Contains("key 'kappa' given twice"));
  CHECK_THAT(errorOf(std::string(R"({"path": [)") + kStep + R"(], "path": []})"),
             Contains("key 'path' given twice"));
  CHECK_THAT(errorOf(R"({"status": "exact", "grasp": {"case": 1, "case": 2}, "path": []})"),
             Contains("key 'grasp.case' given twice"));
  // Equal keys in different objects are not duplicates.
  CHECK(parseConfigurations(std::string("[") + kStep + ", " + kStep + "]", "p", loadArm("octarm"))
            .size() == 2);
  CHECK_THAT(errorOf(std::string("[") + kStep + std::string(1, '\0') + "]"), Contains("NUL byte"));
  CHECK_THAT(errorOf("[{\"kappa\": [1, 2, 3],"), Contains("malformed JSON"));
}
