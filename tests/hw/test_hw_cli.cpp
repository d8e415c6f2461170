// cgrasp execute and cgrasp arm-sim as a user runs them: exit codes, one-line errors, and
// the two ends talking over loopback in two processes.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/CliRun.h"

using namespace cgrasp::test;

namespace {
const std::string kSource = CGRASP_SOURCE_DIR;
const std::string kOp1 = kSource + "/data/scenes/op1_grasp_lift.yaml";
const std::string kExample = kSource + "/data/scenes/example.yaml";
const char* const kShortPath = R"([
  {"kappa": [0.0, 3.5, 0.0], "length": [0.30, 0.30, 0.40]},
  {"kappa": [0.2, 3.55, 0.6], "length": [0.305, 0.30, 0.40]}])";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool oneLine(const std::string& err) {
  return !err.empty() && err.find('\n') == err.size() - 1;
}

/// `cgrasp arm-sim` in a child process, stdout and stderr to files.
struct ArmSimProcess {
  pid_t pid = -1;
  std::string out = uniqueTempFile("armsim_out", ".txt");
  std::string err = uniqueTempFile("armsim_err", ".txt");
  explicit ArmSimProcess(const std::vector<std::string>& args) {
    pid = ::fork();
    if (pid == 0) {
      std::vector<char*> argv{const_cast<char*>(CGRASP_CLI), const_cast<char*>("arm-sim")};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr))
        ::_exit(99);
      ::execv(CGRASP_CLI, argv.data());
      ::_exit(98);
    }
  }
  /// The port it announced on stderr; 0 if it exited or 60 s passed first.
  int port() {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      const std::string text = readFile(err);
      const auto at = text.find("listening on 127.0.0.1:");
      if (at != std::string::npos && text.find(',', at) != std::string::npos)
        return std::stoi(text.substr(at + 23));
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        pid = -1;
        return 0;
      }
      std::this_thread::sleep_for(
          std::chrono::milliseconds(20));  // polling a file, with a deadline
    }
    return 0;
  }
  /// SIGTERM, then the exit code.
  int terminate() {
    if (pid < 0) return -1;
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~ArmSimProcess() {
    if (pid > 0) terminate();
    std::remove(out.c_str());
    std::remove(err.c_str());
  }
};
}  // namespace

TEST_CASE("cgrasp execute --sim drives a planned path to its grasp") {
  const CliResult plan = runCli("plan --scene " + kOp1 + " --seed 1 --json");
  REQUIRE(plan.code == 0);
  const std::string path = writeTempFile("cgrasp_plan", ".json", plan.out);
  const CliResult r =
      runCli("execute --scene " + kOp1 + " --path " + path + " --sim --fast --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "reached");
  CHECK(j["setpoints"].get<size_t>() > 100);
  CHECK(j["max_tracking_error"].get<double>() < 0.05);
  CHECK(j["duration"].get<double>() > 1.0);
  std::remove(path.c_str());
}

TEST_CASE("cgrasp execute: bad input is exit 2 with one line, an abort exit 1") {
  const std::string good = writeTempFile("cgrasp_path", ".json", kShortPath);
  SECTION("a bad --udp address") {
    const CliResult r = runCli("execute --scene " + kExample + " --path " + good +
                               " --no-verify --udp 127.0.0.1:99999");
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find("--udp") != std::string::npos);
  }
  SECTION("a control period or ramp no arm can use, named") {
    // A nanosecond period or a ramp of 1e9 s once ran (and filled memory) for hours.
    for (const char* bad :
         {"--period 1e-9", "--period 100", "--ramp 1e9", "--silence-timeout -1"}) {
      const CliResult r = runCli("execute --scene " + kExample + " --path " + good +
                                 " --no-verify --sim --fast " + bad);
      CHECK(r.code == 2);
      CHECK(oneLine(r.err));
      CHECK(r.err.find(std::string(bad).substr(0, std::string(bad).find(' '))) !=
            std::string::npos);
    }
  }
  SECTION("a path that is not certified in the scene: exit 2, as simulate refuses it") {
    // kShortPath does not end on a grasp of example.yaml's target.
    const CliResult r = runCli("execute --scene " + kExample + " --path " + good + " --sim --fast");
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find("not a certified grasp path") != std::string::npos);
    CHECK(r.err.find("--no-verify") != std::string::npos);
  }
  SECTION("a path file that does not parse") {
    const std::string bad = writeTempFile("cgrasp_path", ".json", "[{\"kappa\": [0, 3.5");
    const CliResult r = runCli("execute --scene " + kExample + " --path " + bad + " --sim");
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find(bad) != std::string::npos);
    std::remove(bad.c_str());
  }
  SECTION("a waypoint outside the arm's ranges names waypoint and variable") {
    const std::string out = writeTempFile("cgrasp_path", ".json", R"([
      {"kappa": [0.0, 3.5, 0.0], "length": [0.30, 0.30, 0.40]},
      {"kappa": [0.0, 3.5, 9.0], "length": [0.30, 0.30, 0.40]}])");
    const CliResult r =
        runCli("execute --scene " + kExample + " --path " + out + " --no-verify --sim");
    CHECK(r.code == 2);
    CHECK(oneLine(r.err));
    CHECK(r.err.find("waypoint 1") != std::string::npos);
    CHECK(r.err.find("kappa[2]") != std::string::npos);
    std::remove(out.c_str());
  }
  SECTION("a simulated arm away from the start: exit 1, nothing sent") {
    const CliResult r = runCli("execute --scene " + kExample + " --path " + good +
                               " --no-verify --sim --fast --sim-kappa 0 3.5 2 "
                               "--sim-length 0.3 0.3 0.4 --json");
    CHECK(r.code == 1);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "away_from_start");
    CHECK(j["setpoints"] == 0);
  }
  std::remove(good.c_str());
}

TEST_CASE("cgrasp arm-sim and cgrasp execute over loopback, in two processes") {
  ArmSimProcess sim({"--arm", "octarm", "--udp", "127.0.0.1:0", "--json", "--start-kappa", "0",
                     "3.5", "0", "--start-length", "0.3", "0.3", "0.4"});
  const int port = sim.port();
  REQUIRE(port > 0);
  const std::string path = writeTempFile("cgrasp_path", ".json", kShortPath);
  const CliResult r = runCli("execute --scene " + kExample + " --path " + path +
                             " --no-verify --udp 127.0.0.1:" + std::to_string(port) +
                             " --silence-timeout 2 --json");
  INFO(r.err);
  CHECK(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["status"] == "reached");
  CHECK(sim.terminate() == 0);
  const auto counters = nlohmann::json::parse(readFile(sim.out));
  CHECK(counters["accepted"] == j["setpoints"]);
  CHECK(counters["rejected"] == 0);
  CHECK(counters["malformed"] == 0);
  CHECK(counters["stops"] == 2);
  std::remove(path.c_str());
}

TEST_CASE("cgrasp arm-sim: a port in use is exit 2 with one line") {
  ArmSimProcess first({"--udp", "127.0.0.1:0"});
  const int port = first.port();
  REQUIRE(port > 0);
  const CliResult r = runCli("arm-sim --udp 127.0.0.1:" + std::to_string(port));
  CHECK(r.code == 2);
  CHECK(oneLine(r.err));
  CHECK(r.err.find(std::to_string(port)) != std::string::npos);
  CHECK(first.terminate() == 0);
}
