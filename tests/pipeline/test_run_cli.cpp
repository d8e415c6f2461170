// `cgrasp run` as CONVENTIONS.md §11 fixes it: the JSON, the statuses and the exit codes.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/CliRun.h"

using namespace cgrasp::test;

namespace {
const std::string kSource = CGRASP_SOURCE_DIR;
const std::string kCamera = kSource + "/data/cameras/kinect_overhead.yaml";
const std::string kStart = " --start-kappa -1.8 3.3 -4.0 --start-length 0.30 0.28 0.35";

/// op3 rendered with the arm in view (the renderer of `cgrasp render-depth`).
const std::string& op3Depth() {
  static const std::string path = [] {
    const std::string out = uniqueTempFile("cgrasp_op3", ".pgm");
    const CliResult r =
        runCli("render-depth --scene " + kSource + "/data/scenes/op3_grasp_avoid.yaml --camera " +
                   kCamera + " --out " + out + " --with-arm --noise 0.002",
               120);
    REQUIRE(r.code == 0);
    return out;
  }();
  return path;
}

std::string emptyTableDepth() {
  const std::string scene = writeTempFile(
      "cgrasp_empty", ".yaml",
      "arm: octarm\nstart: {kappa: [-1.8, 3.3, -4.0], length: [0.30, 0.28, 0.35]}\n"
      "target: far\nobjects:\n  - {id: far, circle: {center: [9.0, 9.0], radius: 0.01}}\n");
  const std::string out = uniqueTempFile("cgrasp_empty", ".pgm");
  const CliResult r = runCli(
      "render-depth --scene " + scene + " --camera " + kCamera + " --out " + out + " --with-arm",
      120);
  REQUIRE(r.code == 0);
  std::remove(scene.c_str());
  return out;
}
}  // namespace

TEST_CASE("run --sim grasps op3's foam box and prints §11's JSON") {
  const CliResult r = runCli("run --depth " + op3Depth() + " --camera " + kCamera + kStart +
                                 " --wrap 0.8 --squeeze 0.01 --sim --json",
                             300);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["status"] == "grasped");
  REQUIRE(j["objects"].size() == 2);
  for (const char* key : {"target", "objects", "grasp", "path", "execution", "times"}) {
    INFO(key);
    REQUIRE(j.contains(key));
  }
  for (const char* key :
       {"object_detection", "grasp_generation", "path_generation", "execution", "delay", "lift"}) {
    INFO(key);
    REQUIRE(j["times"].contains(key));
  }
  for (const char* key : {"case", "circles", "kappa", "length", "force_closure", "quality"}) {
    INFO(key);
    REQUIRE(j["grasp"].contains(key));
  }
  REQUIRE(j["execution"]["setpoints"].get<int>() > 100);
  REQUIRE(j["times"]["delay"].get<double>() == Approx(1.0));
  REQUIRE(j["path"][0]["kappa"][0].get<double>() == Approx(-1.8));
}

TEST_CASE("run: an empty table with the arm in view is no_object, exit 1") {
  const std::string depth = emptyTableDepth();
  const CliResult r =
      runCli("run --depth " + depth + " --camera " + kCamera + kStart + " --sim --json", 120);
  REQUIRE(r.code == 1);
  REQUIRE(nlohmann::json::parse(r.out)["status"] == "no_object");
  std::remove(depth.c_str());
}

TEST_CASE("run: a target that is not graspable is exit 1 with the analysis' reason") {
  const CliResult r = runCli("run --depth " + op3Depth() + " --camera " + kCamera + kStart +
                                 " --target object_2 --sim --json",
                             120);
  REQUIRE(r.code == 1);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["status"] == "not_graspable");
  REQUIRE(j["reason"].get<std::string>().find("curvature") != std::string::npos);
}

TEST_CASE("run: bad input is exit 2 with one line") {
  const std::string base = "run --depth " + op3Depth() + " --camera " + kCamera;
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases = {
      {base + kStart, "choose one arm"},
      {base + kStart + " --sim --physics", "choose one arm"},
      {base + " --start-kappa -1.8 3.3 --start-length 0.30 0.28 0.35 --sim", "--start-kappa"},
      {base + " --start-kappa -1.8 3.3 -40 --start-length 0.30 0.28 0.35 --sim", "--start-kappa"},
      {base + kStart + " --sim --wrap 3", "wrap"},
      {base + kStart + " --sim --margin -1", "--margin"},
      {base + kStart + " --sim --delay nan", "--delay"},
      {base + kStart + " --sim --target ''", "--target"},
      {"run --depth /nonexistent.pgm --camera " + kCamera + kStart + " --sim", "/nonexistent.pgm"},
      {base + kStart + " --udp not-an-endpoint", "--udp"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const CliResult r = runCli(c.args, 120);
    REQUIRE(r.code == 2);
    REQUIRE(r.err.find(c.fragment) != std::string::npos);
    REQUIRE(r.err.find('\n') == r.err.size() - 1);
  }
}

TEST_CASE("run --frames replans on the frames render-depth --script wrote") {
  const std::string frames = uniqueTempFile("cgrasp_frames");  // a unique name for a folder
  std::remove(frames.c_str());
  const CliResult rendered = runCli("render-depth --script " + kSource +
                                        "/data/scenes/replan_target_pushed.yaml --camera " +
                                        kCamera + " --out " + frames + " --json",
                                    300);
  INFO(rendered.err);
  REQUIRE(rendered.code == 0);
  REQUIRE(nlohmann::json::parse(rendered.out)["frames"] == 97);
  const CliResult r = runCli("run --frames " + frames + " --frame-period 0.25 --camera " + kCamera +
                                 kStart + " --wrap 0.8 --squeeze 0.01 --sim --seed 1 --json",
                             300);
  INFO(r.err);
  INFO(r.out);  // the status and its reason, when it is not grasped
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "grasped");
  CHECK(j["frames_seen"].get<int>() > 10);
  REQUIRE(!j["replans"].empty());
  CHECK(j["replans"][0]["cause"].get<std::string>().find("the target moved") == 0);
  CHECK(j["replans"][0]["planned"] == true);
  CHECK(j["replans"][0]["problem"] == "rebuilt");  // a moved target has new grasps

  // Bad input: one line, exit 2.
  for (const std::string& bad :
       {"run --frames /nonexistent --camera " + kCamera + kStart + " --sim",
        "run --frames " + frames + " --camera " + kCamera + kStart + " --physics",
        "run --frames " + frames + " --frame-period 0 --camera " + kCamera + kStart + " --sim",
        "run --camera " + kCamera + kStart + " --sim",
        "render-depth --script " + kSource + "/data/scenes/op3_grasp_avoid.yaml --camera " +
            kCamera + " --out " + frames}) {
    INFO(bad);
    const CliResult b = runCli(bad, 120);
    CHECK(b.code == 2);
    CHECK(std::count(b.err.begin(), b.err.end(), '\n') == 1);
  }
  std::filesystem::remove_all(frames);
}
