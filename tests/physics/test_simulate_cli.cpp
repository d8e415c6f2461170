// `cgrasp simulate` as CONVENTIONS.md §10 fixes it: the JSON keys, exit 0 when lifted, 1
// when the run completed without a lift, 2 on bad input; and its pictures.
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/CliRun.h"

using namespace cgrasp::test;

namespace {
const std::string kScenes = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/";

const std::string& op1Plan() {
  static const std::string path = [] {
    const CliResult plan = runCli("plan --scene " + kScenes + "op1_grasp_lift.yaml --json", 120);
    REQUIRE(plan.code == 0);
    return writeTempFile("cgrasp_op1_plan", ".json", plan.out);
  }();
  return path;
}
}  // namespace

TEST_CASE("simulate prints §10's JSON and exits 0 when the target is lifted") {
  const CliResult r = runCli(
      "simulate --scene " + kScenes + "op1_grasp_lift.yaml --path " + op1Plan() + " --json", 300);
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"lifted", "rise", "slip", "tilt", "target_push", "max_grip_force",
                          "touched", "sim_time", "wall_time"}) {
    INFO(key);
    REQUIRE(j.contains(key));
  }
  REQUIRE(j["lifted"] == true);
  REQUIRE(j["rise"].get<double>() >= 0.04);
  REQUIRE(j["touched"].empty());
  REQUIRE(j["wall_time"].get<double>() > 0.0);
  REQUIRE(j["sim_time"].get<double>() > j["wall_time"].get<double>());
}

TEST_CASE("simulate exits 1 when the run completes without a lift") {
  // The same path and scene with a frictionless target: the run completes, nothing lifts.
  std::ifstream in(kScenes + "op1_grasp_lift.yaml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const std::string key = "{id: foam_box,";
  text.replace(text.find(key), key.size(), "{id: foam_box, friction: 0.0,");
  const std::string frictionless = writeTempFile("cgrasp_frictionless", ".yaml", text);
  // The arm reference "octarm" is built in, so the scene works from any folder.
  const CliResult r = runCli(
      "simulate --scene " + frictionless + " --path " + op1Plan() + " --delay 0.5 --json", 300);
  INFO(r.err);
  REQUIRE(r.code == 1);
  REQUIRE(nlohmann::json::parse(r.out)["lifted"] == false);
  std::remove(frictionless.c_str());
}

TEST_CASE("simulate --svg and --plot write a well-formed SVG and a PNG") {
  const std::string svg = uniqueTempFile("cgrasp_sim", ".svg");
  const std::string png = uniqueTempFile("cgrasp_sim", ".png");
  const CliResult r = runCli("simulate --scene " + kScenes + "op1_grasp_lift.yaml --path " +
                                 op1Plan() + " --svg " + svg + " --plot " + png,
                             300);
  INFO(r.err);
  REQUIRE(r.code == 0);
  REQUIRE(r.out.find("lifted") != std::string::npos);
  const std::string parse =
      "python3 -c 'import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])' " + svg;
  REQUIRE(std::system(parse.c_str()) == 0);
  std::ifstream image(png, std::ios::binary);
  char magic[8] = {};
  image.read(magic, 8);
  REQUIRE(std::string(magic + 1, 3) == "PNG");
  std::remove(svg.c_str());
  std::remove(png.c_str());
}

TEST_CASE("simulate: bad input is exit 2 with one line naming what is wrong") {
  const std::string scene = kScenes + "op1_grasp_lift.yaml";
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases = {
      {"--scene " + scene + " --path " + op1Plan() + " --delay -1", "--delay"},
      {"--scene " + scene + " --path " + op1Plan() + " --lift nan", "--lift"},
      {"--scene " + scene + " --path " + op1Plan() + " --links 1", "links per section"},
      // Both once ran for hours: a billion seconds of waiting, a nanosecond time step.
      {"--scene " + scene + " --path " + op1Plan() + " --delay 1e9", "--delay"},
      {"--scene " + scene + " --path " + op1Plan() + " --timestep 1e-9", "--timestep"},
      {"--scene " + scene + " --path /nonexistent/plan.json", "/nonexistent/plan.json"},
      {"--scene /nonexistent/scene.yaml --path " + op1Plan(), "/nonexistent/scene.yaml"},
      {"--scene " + kScenes + "op2_avoid_two.yaml --path " + op1Plan(), "not a certified"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const CliResult r = runCli("simulate " + c.args, 300);
    REQUIRE(r.code == 2);
    REQUIRE(r.err.find(c.fragment) != std::string::npos);
    REQUIRE(r.err.find('\n') == r.err.size() - 1);
  }
}

TEST_CASE("run --physics waits, lifts and reports lifted or not_lifted with the lift's time") {
  const std::string camera = kScenes + "../cameras/kinect_overhead.yaml";
  const std::string depth = uniqueTempFile("cgrasp_op1_frame", ".pgm");
  REQUIRE(runCli("render-depth --scene " + kScenes + "op1_grasp_lift.yaml --camera " + camera +
                     " --out " + depth + " --with-arm",
                 120)
              .code == 0);
  const CliResult r = runCli("run --depth " + depth + " --camera " + camera +
                                 " --start-kappa -1.8 3.3 -4.0 --start-length 0.30 0.28 0.35"
                                 " --wrap 0.8 --squeeze 0.01 --physics --delay 0.5 --json",
                             300);
  INFO(r.err);
  const auto j = nlohmann::json::parse(r.out);
  const std::string status = j["status"];
  REQUIRE((status == "lifted" || status == "not_lifted"));
  REQUIRE(r.code == (status == "lifted" ? 0 : 1));
  REQUIRE(j["times"]["delay"].get<double>() == Approx(0.5));
  REQUIRE(j["times"]["lift"].get<double>() == Approx(3.0));  // 2 s rising, 1 s held
  REQUIRE(j["execution"]["summary"].get<std::string>().find("lifted") != std::string::npos);
  std::remove(depth.c_str());
}

TEST_CASE("the README's demo lifts operation 3's box in physics, and so does run on its frame") {
  const CliResult demo = runCli("demo --json --svg " + uniqueTempFile("cgrasp_demo", ".svg") +
                                    " --trajectory " + uniqueTempFile("cgrasp_demo", ".csv") +
                                    " --report " + uniqueTempFile("cgrasp_demo", ".html"),
                                300);
  INFO(demo.err);
  REQUIRE(demo.code == 0);
  const auto d = nlohmann::json::parse(demo.out);
  CHECK(d["status"] == "lifted");
  CHECK(d["back_end"] == "MuJoCo physics");
  CHECK(d["objects"] == 2);
  CHECK(d["times"]["lift"].get<double>() == Approx(3.0));
  const CliResult r = runCli("run --depth " + kScenes + "op3_depth.png --camera " + kScenes +
                                 "../cameras/kinect_overhead.yaml"
                                 " --start-kappa -1.8 3.3 -4.0 --start-length 0.30 0.28 0.35"
                                 " --wrap 0.8 --squeeze 0.01 --physics --json",
                             300);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["status"] == "lifted");
}
