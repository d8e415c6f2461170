// `cgrasp check` (CONVENTIONS.md §7): judges configurations against a scene by the rules of
// a valid path (§6) and reports validity, clearance and what each one touches.
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "CliSupport.h"
#include "cgrasp/kinematics/InputError.h"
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
  bool json = false;
};

std::vector<double> numberList(const nlohmann::json& j, const std::string& where, int expected) {
  if (!j.is_array()) throw InputError(where + ": expected a list of numbers");
  if (static_cast<int>(j.size()) != expected) {
    throw InputError(where + ": expected " + std::to_string(expected) +
                     " values (one per section), got " + std::to_string(j.size()));
  }
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) {
      throw InputError(where + "[" + std::to_string(i) + "]: expected a number, got " +
                       j[i].dump());
    }
    const double v = j[i].get<double>();
    if (!std::isfinite(v)) {
      throw InputError(where + "[" + std::to_string(i) + "]: expected a finite number");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<Configuration> readConfigs(const std::string& path, const Arm& arm) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open configurations file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(path + ": malformed JSON: " + what);
  }
  if (!j.is_array()) {
    throw InputError(path + ": expected a list of {\"kappa\": [...], \"length\": [...]}");
  }
  std::vector<Configuration> out;
  for (size_t k = 0; k < j.size(); ++k) {
    const std::string where = path + ": [" + std::to_string(k) + "]";
    const nlohmann::json& e = j[k];
    if (!e.is_object())
      throw InputError(where + ": expected {\"kappa\": [...], \"length\": [...]}");
    for (const auto& item : e.items()) {
      if (item.key() != "kappa" && item.key() != "length") {
        throw InputError(where + "." + item.key() + ": unknown key");
      }
    }
    if (!e.contains("kappa")) throw InputError(where + ".kappa: missing");
    if (!e.contains("length")) throw InputError(where + ".length: missing");
    const int n = arm.sectionCount();
    const std::vector<double> kappa = numberList(e["kappa"], where + ".kappa", n);
    const std::vector<double> length = numberList(e["length"], where + ".length", n);
    Configuration q(n);
    for (int i = 0; i < n; ++i) {
      q.kappa[i] = kappa[static_cast<size_t>(i)];
      q.length[i] = length[static_cast<size_t>(i)];
    }
    out.push_back(q);
  }
  return out;
}

int runCheck(const CheckOptions& o) {
  const Scene scene = loadScene(o.scene);
  const std::vector<Configuration> configs = readConfigs(o.configs, scene.arm);
  std::unique_ptr<CollisionChecker> checker;
  if (o.checker == "exact") {
    checker = std::make_unique<ExactPlanarChecker>(scene);
  } else if (o.checker == "fcl") {
    if (!(o.excess > 0.0) || !std::isfinite(o.excess)) {
      throw InputError("--excess: must be a positive number of metres");
    }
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
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print JSON");
  bind(cmd, result, [o]() { return runCheck(*o); });
}

const CommandRegistration registration(30, addCheckCommand);

}  // namespace

}  // namespace cgrasp::cli
