// cgrasp generate: a reproducible clutter suite of scenes that are feasible by
// construction, each with its witness path (SceneGenerator.h).
#include <ompl/util/Console.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/SceneGenerator.h"

namespace cgrasp::cli {

namespace {
struct GenerateOptions {
  std::string arm = "octarm";
  int count = 100;
  std::uint64_t seed = 1;
  std::string obstacles = "1-4";
  std::string out;
  bool json = false;
};

std::pair<int, int> parseRange(const std::string& text) {
  const auto dash = text.find('-');
  try {
    size_t used = 0;
    if (dash == std::string::npos) {
      const int n = std::stoi(text, &used);
      if (used == text.size()) return {n, n};
    } else {
      const int a = std::stoi(text.substr(0, dash), &used);
      size_t used_b = 0;
      const int b = std::stoi(text.substr(dash + 1), &used_b);
      if (used == dash && used_b == text.size() - dash - 1) return {a, b};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--obstacles: expected N or MIN-MAX, got '" + text + "'");
}

int runGenerate(const GenerateOptions& o) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  if (o.count < 1) throw InputError("--count: expected at least 1, got " + std::to_string(o.count));
  SceneGeneratorOptions options;
  options.seed = o.seed;
  std::tie(options.min_obstacles, options.max_obstacles) = parseRange(o.obstacles);
  const Arm arm = loadArm(o.arm);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError(o.out + ": cannot create folder (" + ec.message() + ")");
  const auto scenes = generateScenes(arm, o.count, options);
  nlohmann::json files = nlohmann::json::array();
  for (size_t k = 0; k < scenes.size(); ++k) {
    std::ostringstream name;
    name << "scene_" << std::setw(3) << std::setfill('0') << k;
    const std::string base = (std::filesystem::path(o.out) / name.str()).string();
    const std::string arm_ref =
        arm.name() == o.arm ? o.arm : std::filesystem::absolute(o.arm).string();
    std::ofstream yaml(base + ".yaml");
    yaml << sceneToYaml(scenes[k].scene, arm_ref,
                        "cgrasp generate --seed " + std::to_string(o.seed) + " --obstacles " +
                            o.obstacles + ": scene " + std::to_string(k) + "; witness path in " +
                            name.str() + ".witness.json");
    nlohmann::json witness = nlohmann::json::array();
    for (const auto& q : scenes[k].witness) {
      witness.push_back(
          {{"kappa", std::vector<double>(q.kappa.data(), q.kappa.data() + q.sections())},
           {"length", std::vector<double>(q.length.data(), q.length.data() + q.sections())}});
    }
    std::ofstream(base + ".witness.json") << witness.dump(1) << '\n';
    if (!yaml) throw InputError(base + ".yaml: cannot write scene file");
    files.push_back(base + ".yaml");
  }
  if (o.json) {
    printJson({{"scenes", files}});
  } else {
    std::cout << "wrote " << files.size() << " scenes and their witness paths to " << o.out << '\n';
  }
  return kSolved;
}

void addGenerateCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate a clutter suite of feasible scenes");
  cmd->add_option("--arm", o->arm, "Built-in arm name or arm file")->capture_default_str();
  cmd->add_option("--count", o->count, "Number of scenes")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed: scene k depends only on (seed, k)")
      ->capture_default_str()
      ->check(seedValidator());
  cmd->add_option("--obstacles", o->obstacles, "Obstacles per scene, N or MIN-MAX")
      ->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runGenerate(*o); });
}
const CommandRegistration registration(50, addGenerateCommand);
}  // namespace

}  // namespace cgrasp::cli
