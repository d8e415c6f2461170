// cgrasp bench: OMPL benchmark logs over scenes and planners (CONVENTIONS.md §7), for
// ompl_benchmark_statistics and Planner Arena.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <iostream>
#include <sstream>

#include "CliSupport.h"
#include "cgrasp/benchmarks/GraspBenchmark.h"
#include "cgrasp/common/InputError.h"

namespace cgrasp::cli {

namespace {
struct BenchOptions {
  std::vector<std::string> scenes;
  std::string planners = "GraspConnect,RRTConnect";
  std::vector<std::string> params;
  unsigned int runs = 10;
  double time = 1.0;
  double memory = 4096.0;
  std::string shard = "0/1";
  std::string checker = "exact";
  long long seed = -1;
  std::string log;
  bool progress = false;
  bool json = false;
};

std::vector<std::string> splitComma(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

int runBench(const BenchOptions& o) {
  if (o.seed >= 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  GraspBenchmarkRequest request;
  request.scenes = o.scenes;
  request.planners = splitComma(o.planners);
  request.parameters = o.params;
  request.runs = o.runs;
  request.time = o.time;
  request.memory = o.memory;
  request.shard = parseShard(o.shard);
  if (o.checker == "fcl")
    request.checker = CheckerKind::Fcl;
  else if (o.checker != "exact")
    throw InputError("--checker: expected exact or fcl, got '" + o.checker + "'");
  request.log = o.log;
  request.progress = o.progress;
  const auto logs = runGraspBenchmark(request);
  if (o.json) {
    printJson({{"logs", logs}});
  } else {
    for (const auto& log : logs) std::cout << "wrote " << log << '\n';
  }
  return kSolved;
}

void addBenchCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand("bench", "Benchmark planners with OMPL's harness");
  cmd->add_option("--scene", o->scenes, "Scene file (repeatable)")->required();
  cmd->add_option("--planners", o->planners, "Comma-separated planner names")
      ->capture_default_str();
  cmd->add_option("--param", o->params,
                  "name=value for every planner that has it, or Planner.name=value");
  cmd->add_option("--runs", o->runs, "Runs per planner and scene")
      ->check(rangeOf(1, 1e6))
      ->capture_default_str();
  cmd->add_option("--time", o->time, "Time limit per run, seconds")
      ->check(rangeOf(1e-6, 3600.0))
      ->capture_default_str();
  cmd->add_option("--memory", o->memory, "Memory limit per run, MB")
      ->check(rangeOf(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--shard", o->shard, "Slice I/N of the runs (merge logs afterwards)")
      ->capture_default_str();
  cmd->add_option("--checker", o->checker, "Collision checker: exact or fcl")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "OMPL's global random seed")
      ->check(CLI::Range(1LL, 4294967295LL));
  cmd->add_option("--log", o->log, "Log file (one scene) or folder (several)")->required();
  cmd->add_flag("--progress", o->progress, "Show OMPL's progress bar");
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runBench(*o); });
}
const CommandRegistration registration(60, addBenchCommand);
}  // namespace

}  // namespace cgrasp::cli
