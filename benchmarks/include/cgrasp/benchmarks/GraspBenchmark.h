/// \file GraspBenchmark.h
/// Planner comparisons with OMPL's own harness (ompl::tools::Benchmark), so the logs
/// load into `ompl_benchmark_statistics` and Planner Arena.
///
/// One experiment per scene. Experiment parameters: arm, scene, obstacle count, checker,
/// the grasp cases with free configurations, the goal size and the shard. Run
/// properties added to OMPL's own: the grasp case reached, the path cost before and
/// after cgrasp's certified simplification (and its time), and the collision queries.
/// Logs begin "OMPL version 1.5.2" (the Debian build leaves the version empty, which
/// Planner Arena rejects).
#pragma once

#include <string>
#include <vector>

#include "cgrasp/planners/GraspProblem.h"
#include "cgrasp/planners/PlannerRegistry.h"

namespace cgrasp {

/// One slice of a sweep: run r of every (scene, planner) belongs to shard r mod count.
struct Shard {
  unsigned int index = 0;
  unsigned int count = 1;
};
/// Parses "I/N" with 0 <= I < N. Throws InputError.
Shard parseShard(const std::string& text);

struct GraspBenchmarkRequest {
  std::vector<std::string> scenes;    ///< scene files
  std::vector<std::string> planners;  ///< registry names
  /// Parameters for every planner that has them ("range=0.2"), or for one
  /// ("RRTConnect.range=0.2").
  std::vector<std::string> parameters;
  unsigned int runs = 10;
  double time = 1.0;       ///< per run, seconds
  double memory = 4096.0;  ///< per run, MB
  Shard shard;
  CheckerKind checker = CheckerKind::Exact;
  /// A file (one scene) or a folder (one log per scene, named after it).
  std::string log;
  bool progress = false;
};

/// Runs the sweep and writes the logs; returns their paths. Throws InputError for bad
/// scenes, planners or parameters.
std::vector<std::string> runGraspBenchmark(const GraspBenchmarkRequest& request);

}  // namespace cgrasp
