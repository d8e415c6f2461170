#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/Scene.h"
#include "support/CliRun.h"

using namespace cgrasp;

namespace {

using Run = cgrasp::test::CliResult;

Run run(const std::string& args, int timeout_seconds = 0) {
  return cgrasp::test::runCli(args, timeout_seconds);
}

std::string writeConfigs(const std::string& name, const std::string& text) {
  // A file of its own per call: parallel test runs never share one.
  const auto dot = name.rfind('.');
  return cgrasp::test::writeTempFile(name.substr(0, dot), name.substr(dot), text);
}

const std::string kScene = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/example.yaml";

}  // namespace

TEST_CASE("cgrasp check reports validity, clearance and hits per configuration") {
  // The start (valid), one through the can, one outside section 2's range, one curled onto
  // itself so that sections 1 and 3 meet.
  const std::string configs = writeConfigs("cgrasp_check_configs.json", R"([
    {"kappa": [0.0, 3.5, 0.0], "length": [0.30, 0.30, 0.40]},
    {"kappa": [0.92, 3.71, 7.23], "length": [0.33, 0.42, 0.47]},
    {"kappa": [0.0, 1.0, 0.0], "length": [0.30, 0.30, 0.40]}
  ])");
  const Scene scene = loadScene(kScene);
  const ExactPlanarChecker exact(scene);
  for (const std::string checker : {"exact", "fcl"}) {
    const Run r = run("check --scene " + kScene + " --configs " + configs + " --checker " +
                      checker + " --json");
    INFO(r.err);
    REQUIRE(r.code == 0);
    const auto j = nlohmann::json::parse(r.out);
    const auto& res = j.at("results");
    REQUIRE(res.size() == 3);
    REQUIRE(res[0]["valid"] == true);
    REQUIRE(res[0]["hits"].empty());
    REQUIRE(res[0]["clearance"].get<double>() > 0.0);
    REQUIRE(res[0]["clearance"].get<double>() ==
            Approx(exact.margins(scene.start).min()).margin(checker == "exact" ? 1e-12 : 1.1e-3));
    for (size_t k = 1; k < 3; ++k) REQUIRE(res[k]["valid"] == false);
    REQUIRE(res[2]["hits"] == nlohmann::json::array({"limits"}));
    REQUIRE(res[1]["clearance"].get<double>() < 0.0);
    REQUIRE(res[1]["hits"] == nlohmann::json::array({"can"}));
  }
}

TEST_CASE("cgrasp check names self-contact, with an arm file relative to the scene") {
  const auto dir = std::filesystem::temp_directory_path() / "cgrasp_check_self";
  std::filesystem::create_directories(dir);
  cgrasp::test::removeAtExit(dir.string());
  std::ofstream(dir / "curly.yaml") << R"(name: curly
sections:
  - {kappa: [-12, 12], length: [0.2, 0.5], radius: 0.04}
  - {kappa: [-12, 12], length: [0.2, 0.5], radius: 0.03}
  - {kappa: [-12, 12], length: [0.2, 0.5], radius: 0.02}
)";
  std::ofstream(dir / "scene.yaml") << R"(arm: curly.yaml
start: {kappa: [0, 0, 0], length: [0.3, 0.3, 0.3]}
target: t
objects:
  - {id: t, circle: {center: [2, 2], radius: 0.1}}
)";
  const std::string configs = writeConfigs("cgrasp_check_self.json", R"([
    {"kappa": [12, 12, 12], "length": [0.5, 0.5, 0.5]}])");
  const Run r =
      run("check --scene " + (dir / "scene.yaml").string() + " --configs " + configs + " --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["results"][0]["valid"] == false);
  REQUIRE(j["results"][0]["hits"] == nlohmann::json::array({"self"}));
  REQUIRE(j["results"][0]["clearance"].get<double>() < 0.0);
}

TEST_CASE("cgrasp check: bad input exits 2 with a one-line message") {
  auto bad = [](const std::string& args, const std::string& fragment) {
    const Run r = run(args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.code == 2);
    REQUIRE(r.err.find(fragment) != std::string::npos);
    REQUIRE(std::count(r.err.begin(), r.err.end(), '\n') <= 1);
  };
  const std::string good = writeConfigs("cgrasp_check_good.json",
                                        R"([{"kappa": [0, 3.5, 0], "length": [0.3, 0.3, 0.4]}])");
  bad("check --scene /nonexistent.yaml --configs " + good + " --json", "/nonexistent.yaml");
  bad("check --scene " + kScene + " --configs /nonexistent.json --json", "/nonexistent.json");
  const std::string malformed = writeConfigs("cgrasp_check_bad1.json", "[{\"kappa\": [0, 3.5");
  bad("check --scene " + kScene + " --configs " + malformed + " --json", "malformed JSON");
  const std::string count =
      writeConfigs("cgrasp_check_bad2.json", R"([{"kappa": [0, 3.5], "length": [0.3, 0.3, 0.4]}])");
  bad("check --scene " + kScene + " --configs " + count + " --json", "[0].kappa: expected 3");
  const std::string nan = writeConfigs("cgrasp_check_bad3.json",
                                       R"([{"kappa": [0, 3.5, null], "length": [0.3, 0.3, 0.4]}])");
  bad("check --scene " + kScene + " --configs " + nan + " --json", "[0].kappa[2]");
  const std::string key = writeConfigs(
      "cgrasp_check_bad4.json", R"([{"kappa": [0, 3.5, 0], "length": [0.3, 0.3, 0.4], "phi": 1}])");
  bad("check --scene " + kScene + " --configs " + key + " --json", "[0].phi: expected a list");
  const std::string unknown = writeConfigs(
      "cgrasp_check_bad5.json", R"([{"kappa": [0, 3.5, 0], "length": [0.3, 0.3, 0.4], "rgb": 1}])");
  bad("check --scene " + kScene + " --configs " + unknown + " --json", "[0].rgb: unknown key");
  bad("check --scene " + kScene + " --configs " + good + " --checker magic --json", "magic");
  // The exact checker has no capsules: an excess given to it was silently ignored.
  bad("check --scene " + kScene + " --configs " + good + " --excess 0.002 --json", "--excess");
  bad("check --scene " + kScene + " --configs " + good + " --checker fcl --excess 1e9 --json",
      "--excess");
  CHECK(
      run("check --scene " + kScene + " --configs " + good + " --checker fcl --excess 0.002 --json")
          .code != 2);
}

TEST_CASE("cgrasp check: absurd but finite values are judged at once, overflow is bad input") {
  const std::string op3 = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/op3_grasp_avoid.yaml";
  // A curvature of 1e22 once made the exact checker walk the arc's 1e21 half turns; lengths
  // of 1e20 made libccd abort. `timeout` turns a hang into exit 124 instead of a stuck CI.
  const std::string absurd = writeConfigs("cgrasp_check_absurd.json", R"([
    {"kappa": [9.99e21, 3.5, 0], "length": [0.3, 0.3, 0.4]},
    {"kappa": [0, 3.5, 0], "length": [1e20, 0.3, 0.4]},
    {"kappa": [-1e300, 3.5, 1e300], "length": [0.3, 1e-300, 1e300]},
    {"kappa": [0, 3.5, 999999], "length": [0.3, 0.3, 999]}])");
  for (const std::string checker : {"exact", "fcl"}) {
    const Run r = run(
        "check --scene " + op3 + " --configs " + absurd + " --checker " + checker + " --json", 60);
    INFO(checker << ": " << r.err);
    REQUIRE(r.code == 0);
    const auto results = nlohmann::json::parse(r.out)["results"];
    REQUIRE(results.size() == 4);
    for (const auto& res : results) {
      CHECK(res["valid"] == false);
      CHECK(res["hits"].back() == "limits");
    }
    // Beyond any meaningful geometry: no clearance. Within it (the last), a real one.
    CHECK(results[0]["clearance"].is_null());
    CHECK(results[3]["clearance"].is_number());
  }
  const std::string overflow = writeConfigs(
      "cgrasp_check_overflow.json", R"([{"kappa": [1e3083, 3.5, 0], "length": [0.3, 0.3, 0.4]}])");
  const Run o = run("check --scene " + op3 + " --configs " + overflow + " --json");
  CHECK(o.code == 2);
  CHECK(o.err.find(overflow) != std::string::npos);
  CHECK(o.err.find("overflow") != std::string::npos);
}

TEST_CASE("a scene whose start lost a key is exit 2 naming it") {
  std::ifstream in(std::string(CGRASP_SOURCE_DIR) + "/data/scenes/op3_grasp_avoid.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("start:");
  const auto end = yaml.find('\n', at);
  yaml.replace(at, end - at, "start: {kappa: [-1.8, 3.3, -4.0], [0.30, 0.28, 0.35]}");
  const std::string scene = writeConfigs("cgrasp_lost_key.yaml", yaml);
  const Run r = run("plan --scene " + scene + " --json");
  CHECK(r.code == 2);
  CHECK(r.err.find(scene + ": start") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}
