#include "cgrasp/kinematics/ConfigurationFile.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "cgrasp/common/InputError.h"
#include "cgrasp/common/InputFile.h"
#include "cgrasp/common/detail/JsonReader.h"

namespace cgrasp {

namespace {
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

}  // namespace

std::vector<Configuration> parseConfigurations(const std::string& text, const std::string& path,
                                               const Arm& arm) {
  nlohmann::json j = detail::parseJson(text, path);
  // `cgrasp plan --json` output carries its path under "path", and only an exact plan's
  // path is one to follow.
  if (j.is_object()) {
    if (j.contains("status") && j["status"] != "exact") {
      throw InputError(path + ": status: the plan is " + j["status"].dump() +
                       ", not \"exact\": it has no path to follow");
    }
    if (!j.contains("path")) {
      throw InputError(path +
                       ": path: missing (expected a plan from `cgrasp plan --json`, or a "
                       "list of {\"kappa\": [...], \"length\": [...]})");
    }
    j = nlohmann::json(j["path"]);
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
      if (item.key() != "kappa" && item.key() != "length" && item.key() != "phi") {
        throw InputError(where + "." + item.key() + ": unknown key");
      }
    }
    if (!e.contains("kappa")) throw InputError(where + ".kappa: missing");
    if (!e.contains("length")) throw InputError(where + ".length: missing");
    const int n = arm.sectionCount();
    const std::vector<double> kappa = numberList(e["kappa"], where + ".kappa", n);
    const std::vector<double> length = numberList(e["length"], where + ".length", n);
    const std::vector<double> phi = e.contains("phi") ? numberList(e["phi"], where + ".phi", n)
                                                      : std::vector<double>(size_t(n), 0.0);
    Configuration q(n);
    for (int i = 0; i < n; ++i) {
      q.kappa[i] = kappa[static_cast<size_t>(i)];
      q.length[i] = length[static_cast<size_t>(i)];
      q.phi[i] = phi[static_cast<size_t>(i)];
    }
    out.push_back(q);
  }
  return out;
}

std::vector<Configuration> readConfigurations(const std::string& path, const Arm& arm) {
  return parseConfigurations(readInputFile(path, "configurations file"), path, arm);
}

}  // namespace cgrasp
