// `cgrasp check` (CONVENTIONS.md §7): judges configurations against a scene by the rules of
// a valid path (§6) and reports validity, clearance and what each one touches.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "CliSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/FclChecker.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::cli {

namespace {

struct CheckOptions {
  std::string scene;
  std::string configs;
  std::string checker = "exact";
  double excess = 1e-3;
  bool excess_given = false;
  bool json = false;
};

int runCheck(const CheckOptions& o) {
  const Scene scene = loadScene(o.scene);
  const std::vector<Configuration> configs = readConfigurations(o.configs, scene.arm);
  std::unique_ptr<CollisionChecker> checker;
  if (o.checker == "exact") {
    // The exact checker has no capsules: an excess would be silently ignored.
    if (o.excess_given)
      throw InputError("--excess: only for --checker fcl (the exact checker has none)");
    checker = std::make_unique<ExactPlanarChecker>(scene);
  } else if (o.checker == "fcl") {
    checker = std::make_unique<FclChecker>(scene, FclCheckerOptions{o.excess});
  } else {
    throw InputError("--checker: unknown checker '" + o.checker + "' (exact, fcl)");
  }
  nlohmann::json results = nlohmann::json::array();
  Evaluation ev;
  for (const Configuration& q : configs) {
    checker->evaluate(q, &ev);
    nlohmann::json r;
    r["valid"] = ev.valid;
    r["clearance"] = ev.clearance;
    r["hits"] = ev.hitNames(scene);
    results.push_back(r);
  }
  const nlohmann::json out = {{"results", results}};
  if (o.json) {
    printJson(out);
  } else {
    for (size_t k = 0; k < results.size(); ++k) {
      std::cout << k << ": " << (results[k]["valid"].get<bool>() ? "valid" : "invalid")
                << " clearance " << results[k]["clearance"].dump() << " hits "
                << results[k]["hits"].dump() << '\n';
    }
  }
  return kSolved;
}

void addCheckCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Judge configurations against a scene: validity, clearance (m) and hits");
  cmd->add_option("--scene", o->scene, "Scene file (YAML)")->required();
  cmd->add_option("--configs", o->configs, "JSON list of {\"kappa\": [...], \"length\": [...]}")
      ->required();
  cmd->add_option("--checker", o->checker, "exact (planar, reference) or fcl (capsules)")
      ->capture_default_str();
  cmd->add_option("--excess", o->excess, "Capsule excess over the tube for --checker fcl, m")
      ->check(rangeOf(1e-6, 0.05))
      ->each([o](const std::string&) { o->excess_given = true; })
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runCheck(*o); });
}

const CommandRegistration registration(30, addCheckCommand);

}  // namespace

}  // namespace cgrasp::cli
