// Bad input to the commands is a one-line error and exit 2, found before any work is done:
// each case here once crashed, ran for hours, wrote the wrong file or passed silently.
#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "support/CliRun.h"

using cgrasp::test::CliResult;
using cgrasp::test::runCli;

namespace {
const std::string kDemo = std::string(CGRASP_SOURCE_DIR) + "/data/scenes/demo.yaml";

bool oneLine(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}
}  // namespace

TEST_CASE("cgrasp bench: an unwritable log, a shared log name or an unused parameter is exit 2") {
  const auto dir = std::filesystem::temp_directory_path() / "cgrasp_bench_bad_input";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "other");
  std::filesystem::copy_file(kDemo, dir / "other" / "demo.yaml");
  const std::string quick = " --runs 1 --time 0.05 --planners GraspConnect,RRTConnect";
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases = {
      // OMPL only printed that it could not write, and the command exited 0.
      {"--scene " + kDemo + " --log /nonexistent/dir/demo.log", "/nonexistent/dir/demo.log"},
      // The second scene's log overwrote the first's.
      {"--scene " + kDemo + " --scene " + (dir / "other" / "demo.yaml").string() + " --log " +
           (dir / "logs").string(),
       "distinct file names"},
      // A parameter no planner has was ignored.
      {"--scene " + kDemo + " --param rnage=0.3 --log " + (dir / "a.log").string(), "rnage"},
      {"--scene " + kDemo + " --param RRT.range=0.3 --log " + (dir / "b.log").string(),
       "RRT.range"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const CliResult r = runCli("bench " + c.args + quick);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find(c.fragment) != std::string::npos);
  }
  // Parameters a planner has are taken, by name or qualified.
  const CliResult good = runCli("bench --scene " + kDemo + " --param RRTConnect.range=0.3" +
                                " --param uncurl=0.5 --log " + (dir / "c.log").string() + quick);
  CHECK(good.code == 0);
  CHECK(std::filesystem::file_size(dir / "c.log") > 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("cgrasp render-depth writes only the image formats it names") {
  const auto out = std::filesystem::temp_directory_path() / "cgrasp_render_bad.jpg";
  std::filesystem::remove(out);
  const CliResult r =
      runCli("render-depth --scene " + kDemo + " --camera " + std::string(CGRASP_SOURCE_DIR) +
             "/data/cameras/kinect_overhead.yaml --out " + out.string());
  CHECK(r.code == 2);
  CHECK(oneLine(r.err));
  CHECK(r.err.find(out.string()) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));  // it once wrote a PGM under this name
}

TEST_CASE("options with a range say which option and value are out of it") {
  const std::string plan =
      (std::filesystem::temp_directory_path() / "cgrasp_bad_plan.json").string();
  REQUIRE(runCli("plan --scene " + kDemo + " --json > " + plan).code == 0);
  const std::vector<std::string> bads = {
      "plan --scene " + kDemo + " --seed 0", "generate --seed -1 --out /tmp/cgrasp_never",
      "fk --kappa 0 3.5 0 --length 0.3 0.3 0.4 --samples 100000000",
      "demo --sim --udp 127.0.0.1:9"};
  for (const std::string& bad : bads) {
    INFO(bad);
    const CliResult r = runCli(bad);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find("--") != std::string::npos);
  }
  // A start configuration outside the ranges is not offered fk's --ignore-limits.
  const CliResult start = runCli("execute --scene " + kDemo + " --path " + plan +
                                 " --sim --fast --sim-kappa 9 3.5 0 --sim-length 0.3 0.3 0.4");
  CHECK(start.code == 2);
  CHECK(start.err.find("--sim-kappa[0]") != std::string::npos);
  CHECK(start.err.find("--ignore-limits") == std::string::npos);
  CHECK(runCli("fk --kappa 9 3.5 0 --length 0.3 0.3 0.4").err.find("--ignore-limits") !=
        std::string::npos);
  std::filesystem::remove(plan);
}

TEST_CASE("cgrasp view refuses trajectories and paths the arm could not have followed") {
  const auto dir = std::filesystem::temp_directory_path() / "cgrasp_view_bad_input";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string plan = (dir / "plan.json").string(), traj = (dir / "traj.json").string();
  REQUIRE(runCli("plan --scene " + kDemo + " --json > " + plan).code == 0);
  REQUIRE(runCli("execute --scene " + kDemo + " --path " + plan + " --trajectory " + traj).code ==
          0);
  auto readAll = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream all;
    all << in.rdbuf();
    return all.str();
  };
  const std::string text = readAll(traj);
  auto view = [&](const std::string& trajectory_text, const std::string& plan_file) {
    const std::string t = (dir / "mutated.json").string();
    std::ofstream(t) << trajectory_text;
    return runCli("view --scene " + kDemo + " --plan " + plan_file + " --trajectory " + t +
                  " --out " + (dir / "v.html").string());
  };
  // The trajectory execute wrote is shown.
  CHECK(view(text, plan).code == 0);
  struct Case {
    std::string from, to, fragment;
  };
  const std::vector<Case> cases = {
      {"{\"time\": 0,", "{\"colour\": 1, \"time\": 0,", "points[0].colour: unknown key"},
      {"{\"period\": 0.01,", "{\"period\": -1, \"extra\": 2,", "extra: unknown key"},
      {"{\"period\": 0.01,", "{\"period\": -1,", "period"},
      {"{\"time\": 0, \"kappa\": [", "{\"time\": 0, \"kappa\": [50, ", "points[0]: kappa[0] = 50"}};
  for (const auto& c : cases) {
    INFO(c.to);
    std::string mutated = text;
    const auto at = mutated.find(c.from);
    REQUIRE(at != std::string::npos);
    mutated.replace(at, c.from.size(), c.to);
    if (c.fragment == "points[0]: kappa[0] = 50") {
      // Drop the first kappa value the insertion displaced, keeping three per point.
      const auto comma = mutated.find(',', at + c.to.size());
      mutated.erase(at + c.to.size(), comma + 1 - (at + c.to.size()));
    }
    const CliResult r = view(mutated, plan);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find(c.fragment) != std::string::npos);
  }
  // Duration and waypoint times that disagree with the setpoints or the plan were drawn as
  // given (the timeline's waypoint marks off the motion).
  const nlohmann::json written = nlohmann::json::parse(text);
  struct Edit {
    std::function<void(nlohmann::json&)> apply;
    std::string fragment;
  };
  const std::vector<Edit> edits = {
      {[](nlohmann::json& t) { t["duration"] = t["duration"].get<double>() + 1.0; }, "duration: "},
      {[](nlohmann::json& t) { t["waypoint_times"].erase(t["waypoint_times"].size() - 1); },
       "times for the plan's"},
      {[](nlohmann::json& t) { std::swap(t["waypoint_times"][0], t["waypoint_times"][1]); },
       "waypoint_times[1]: earlier than the waypoint before"},
      {[](nlohmann::json& t) { t["waypoint_times"][1] = 1e6; }, "is outside the setpoints'"},
  };
  for (const auto& e : edits) {
    nlohmann::json mutated = written;
    e.apply(mutated);
    INFO(e.fragment);
    const CliResult r = view(mutated.dump(), plan);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find(e.fragment) != std::string::npos);
  }
  // A plan waypoint outside the ranges is refused as simulate and execute refuse it.
  const std::string path_only = (dir / "path.json").string();
  std::ofstream(path_only) << R"([{"kappa": [0.0, 3.5, 0.0], "length": [0.30, 0.30, 0.40]},
    {"kappa": [50, 3.5, 0.0], "length": [0.30, 0.30, 0.40]}])";
  const CliResult r = runCli("view --scene " + kDemo + " --plan " + path_only + " --out " +
                             (dir / "w.html").string());
  CHECK(r.code == 2);
  CHECK(r.err.find("path[1]: kappa[0] = 50 is outside") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("endless inputs, NaN limits, runaway times and repeated parameters are exit 2") {
  const std::string plan =
      (std::filesystem::temp_directory_path() / "cgrasp_bad_plan2.json").string();
  REQUIRE(runCli("plan --scene " + kDemo + " --json > " + plan).code == 0);
  // A plan with garbage after a NUL byte: nlohmann's lexer stopped at the NUL.
  const std::string nul =
      (std::filesystem::temp_directory_path() / "cgrasp_bad_plan_nul.json").string();
  {
    std::ifstream in(plan);
    std::stringstream text;
    text << in.rdbuf();
    std::ofstream(nul, std::ios::binary) << text.str() << std::string(1, '\0') << "{{{garbage";
  }
  const std::string camera = std::string(CGRASP_SOURCE_DIR) + "/data/cameras/kinect_overhead.yaml";
  // Refused runs write no log: a stale one from an earlier run must not decide that.
  const std::string never =
      (std::filesystem::temp_directory_path() / "cgrasp_never_written.log").string();
  std::filesystem::remove(never);
  struct Case {
    std::string args, fragment;
  };
  const std::vector<Case> cases = {
      // Each of these ran until killed.
      {"check --scene " + kDemo + " --configs /dev/zero --json", "larger than 64 MiB"},
      {"fk --arm /dev/zero --kappa 0 3.5 0 --length 0.3 0.3 0.4", "larger than 64 MiB"},
      {"detect --depth /dev/zero --camera " + camera + " --json", "larger than 64 MiB"},
      {"plan --scene " + kDemo + " --planner RRTstar --time 1e9 --json", "--time"},
      {"bench --scene " + kDemo + " --runs 1000000000 --time 0.01 --log " + never, "--runs"},
      // NaN passed CLI11's range checks, every comparison with it being false.
      {"execute --scene " + kDemo + " --path " + plan + " --sim --silence-timeout nan",
       "--silence-timeout"},
      {"bench --scene " + kDemo + " --memory nan --log " + never, "--memory"},
      {"simulate --scene " + kDemo + " --path " + plan + " --delay nan", "--delay"},
      // --time 1e10 overflowed into an instant timeout (exit 1).
      {"plan --scene " + kDemo + " --time 1e10 --json", "--time"},
      {"execute --scene " + kDemo + " --path " + nul + " --sim --fast", "NUL byte"},
      {"plan --scene " + kDemo + " --param range=1 --param range=2 --json", "given twice"},
  };
  for (const auto& c : cases) {
    INFO(c.args);
    const CliResult r = runCli(c.args, 60);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find(c.fragment) != std::string::npos);
  }
  CHECK_FALSE(std::filesystem::exists(never));
  std::filesystem::remove(plan);
  std::filesystem::remove(nul);
}

TEST_CASE("an output written over one of the command's own inputs is refused") {
  const auto dir = std::filesystem::temp_directory_path() / "cgrasp_output_over_input";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string scene = (dir / "s.yaml").string(), plan = (dir / "p.json").string();
  std::filesystem::copy_file(kDemo, scene);
  REQUIRE(runCli("plan --scene " + scene + " --json > " + plan).code == 0);
  const auto before = std::filesystem::file_size(plan);
  // Each of these once replaced its input (the plan by HTML or a trajectory) and exited 0.
  for (const std::string& bad : std::vector<std::string>{
           "view --scene " + scene + " --plan " + plan + " --out " + plan,
           "view --scene " + scene + " --plan " + plan + " --out " + scene,
           "execute --scene " + scene + " --path " + plan + " --sim --fast --trajectory " + plan,
           "simulate --scene " + scene + " --path " + plan + " --svg " + plan}) {
    INFO(bad);
    const CliResult r = runCli(bad);
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find("write it elsewhere") != std::string::npos);
  }
  CHECK(std::filesystem::file_size(plan) == before);
  CHECK(runCli("view --scene " + scene + " --plan " + plan + " --out " + (dir / "v.html").string())
            .code == 0);
  std::filesystem::remove_all(dir);
}
