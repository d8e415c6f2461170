#include "cgrasp/benchmarks/GraspBenchmark.h"

#include <ompl/config.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/planners/GraspPathSimplifier.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace {
std::string omplVersion() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

// Benchmark whose log names the OMPL version Planner Arena filters on.
class VersionedBenchmark : public ot::Benchmark {
 public:
  using ot::Benchmark::Benchmark;
  bool saveResultsToStream(std::ostream& out) const override {
    std::ostringstream raw;
    if (!ot::Benchmark::saveResultsToStream(raw)) return false;
    std::string text = raw.str();
    // Debian's OMPL 1.5.2 leaves OMPL_VERSION empty in its config.h; the numeric macros
    // beside it are set, so the version comes from the headers the code was built with.
    const std::string empty = "OMPL version \n";
    if (text.rfind(empty, 0) == 0)
      text.replace(0, empty.size(), "OMPL version " + omplVersion() + "\n");
    out << text;
    return static_cast<bool>(out);
  }
};

std::string joinCases(const std::vector<int>& cases) {
  std::ostringstream os;
  for (size_t i = 0; i < cases.size(); ++i) os << (i ? "," : "") << cases[i];
  return cases.empty() ? "none" : os.str();
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

PlannerParameters parametersFor(const ob::Planner& planner, const std::string& name,
                                const std::vector<std::string>& assignments) {
  PlannerParameters out;
  for (const auto& [key, value] : parsePlannerParameters(assignments)) {
    const auto dot = key.find('.');
    if (dot != std::string::npos) {
      if (key.substr(0, dot) == name) out[key.substr(dot + 1)] = value;
    } else if (planner.params().hasParam(key)) {
      out[key] = value;
    }
  }
  return out;
}
}  // namespace

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    size_t used_a = 0, used_b = 0;
    if (slash != std::string::npos) {
      const unsigned long a = std::stoul(text.substr(0, slash), &used_a);
      const unsigned long b = std::stoul(text.substr(slash + 1), &used_b);
      if (used_a == slash && used_b == text.size() - slash - 1 && b > 0 && a < b) {
        return {static_cast<unsigned>(a), static_cast<unsigned>(b)};
      }
    }
  } catch (const std::exception&) {
  }
  throw InputError("--shard: expected I/N with 0 <= I < N, got '" + text + "'");
}

std::vector<std::string> runGraspBenchmark(const GraspBenchmarkRequest& request) {
  if (request.scenes.empty()) throw InputError("--scene: at least one scene is needed");
  if (request.planners.empty()) throw InputError("--planners: at least one planner is needed");
  if (request.runs < 1) throw InputError("--runs: at least 1");
  if (!(request.time > 0.0)) throw InputError("--time: expected a positive number of seconds");
  for (const auto& p : request.planners) {
    if (!PlannerRegistry::instance().contains(p)) {
      PlannerRegistry::instance().allocate(p, nullptr);  // throws the listing error
    }
  }
  const bool folder = request.scenes.size() > 1 || std::filesystem::is_directory(request.log);
  if (folder) {
    std::error_code ec;
    std::filesystem::create_directories(request.log, ec);
    if (ec) throw InputError(request.log + ": cannot create log folder (" + ec.message() + ")");
  }
  // Every log's name, known before any run: a log that cannot be written, or two scenes
  // that would write the same one, must not cost a whole benchmark to find out.
  std::vector<std::string> log_names;
  std::set<std::string> taken;
  for (const std::string& file : request.scenes) {
    const std::string name = std::filesystem::path(file).stem().string();
    const std::string log =
        folder ? (std::filesystem::path(request.log) / (name + ".log")).string() : request.log;
    if (!taken.insert(log).second) {
      throw InputError(file + ": its log " + log +
                       " is another scene's too (scenes need distinct file names)");
    }
    const bool existed = std::filesystem::exists(log);
    if (!std::ofstream(log, std::ios::app)) throw InputError(log + ": cannot write benchmark log");
    if (!existed) std::filesystem::remove(log);  // the probe leaves nothing behind
    log_names.push_back(log);
  }
  // Runs of this shard: r = index, index + count, ... below runs.
  const unsigned int runs =
      request.runs > request.shard.index
          ? (request.runs - request.shard.index + request.shard.count - 1) / request.shard.count
          : 0;
  std::vector<std::string> logs;
  for (const std::string& file : request.scenes) {
    Scene scene = loadScene(file);
    GraspProblemOptions options;
    options.checker = request.checker;
    options.count_checks = true;
    GraspProblem problem(scene, options);
    const std::string name = std::filesystem::path(file).stem().string();
    if (!problem.feasible()) {
      throw InputError(file + ": infeasible scene, nothing to benchmark (" + problem.reason() +
                       ")");
    }
    og::SimpleSetup& ss = *problem.simpleSetup();
    VersionedBenchmark bench(ss, name);
    bench.addExperimentParameter("arm", "VARCHAR", scene.arm.name());
    bench.addExperimentParameter("scene", "VARCHAR", file);
    bench.addExperimentParameter("obstacles", "INTEGER", std::to_string(scene.objects.size() - 1));
    bench.addExperimentParameter("checker", "VARCHAR", problem.checker()->name());
    bench.addExperimentParameter("free grasp cases", "VARCHAR", joinCases(problem.freeCases()));
    bench.addExperimentParameter("goal configurations", "INTEGER",
                                 std::to_string(problem.goal()->entries().size()));
    bench.addExperimentParameter(
        "shard", "VARCHAR",
        std::to_string(request.shard.index) + "/" + std::to_string(request.shard.count));
    std::set<std::string> used;
    for (const auto& planner_name : request.planners) {
      ob::PlannerPtr planner =
          PlannerRegistry::instance().allocate(planner_name, ss.getSpaceInformation());
      const PlannerParameters parameters =
          parametersFor(*planner, planner_name, request.parameters);
      for (const auto& [key, value] : parameters) {
        used.insert(key);
        used.insert(planner_name + "." + key);
      }
      setPlannerParameters(*planner, parameters);
      bench.addPlanner(planner);
    }
    // A parameter no benchmarked planner has would be silently ignored: say so instead.
    for (const auto& [key, value] : parsePlannerParameters(request.parameters)) {
      if (!used.count(key)) {
        throw InputError("--param " + key + "=" + value + ": none of the planners (" +
                         joinNames(request.planners) + ") has this parameter");
      }
    }
    const CountingChecker* counter = problem.counter();
    auto* counter_mut = const_cast<CountingChecker*>(counter);
    bench.setPreRunEvent([counter_mut](const ob::PlannerPtr&) { counter_mut->reset(); });
    const GraspGoal* goal = problem.goal().get();
    bench.setPostRunEvent(
        [&ss, goal, counter](const ob::PlannerPtr&, ot::Benchmark::RunProperties& run) {
          run["collision checks INTEGER"] = std::to_string(counter->count());
          if (!ss.haveExactSolutionPath()) {
            run["grasp case INTEGER"] = "0";
            return;
          }
          og::PathGeometric path = ss.getSolutionPath();
          run["grasp case INTEGER"] =
              std::to_string(goal->caseOf(path.getState(path.getStateCount() - 1)));
          run["path cost REAL"] = std::to_string(path.length());
          const auto t0 = std::chrono::steady_clock::now();
          const SimplifyReport report = simplifyGraspPath(path, goal);
          run["grasp simplification time REAL"] = std::to_string(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          run["simplified path cost REAL"] = std::to_string(report.length_after);
        });
    ot::Benchmark::Request req(request.time, request.memory, runs, 0.05, request.progress, false,
                               false);
    bench.benchmark(req);
    const std::string& log = log_names[logs.size()];
    const bool saved = bench.saveResultsToFile(log.c_str());
    std::error_code size_error;
    if (!saved || std::filesystem::file_size(log, size_error) == 0 || size_error)
      throw InputError(log + ": cannot write benchmark log");
    logs.push_back(log);
  }
  return logs;
}

}  // namespace cgrasp
