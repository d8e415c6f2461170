#include "CliSupport.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cgrasp/kinematics/InputError.h"

namespace cgrasp::cli {

void bind(CLI::App* command, int* result, CommandBody body) {
  command->callback([result, body = std::move(body)]() { *result = body(); });
}

void printJson(const nlohmann::json& j, bool pretty) {
  std::cout << (pretty ? j.dump(2) : j.dump()) << '\n';
}

void requireFinite(const std::vector<double>& values, const std::string& option) {
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      std::ostringstream os;
      os << option << "[" << i << "]: expected a finite number, got " << values[i];
      throw InputError(os.str());
    }
  }
}

namespace {
void requireCount(const std::vector<double>& values, int n, const std::string& option,
                  const Arm& arm) {
  if (static_cast<int>(values.size()) != n) {
    throw InputError(option + ": expected " + std::to_string(n) + " values (one per section of '" +
                     arm.name() + "'), got " + std::to_string(values.size()));
  }
}

void requireInRange(double v, const Range& r, const std::string& option, size_t i) {
  if (!r.contains(v, 1e-12)) {
    std::ostringstream os;
    os << option << "[" << i << "]: " << v << " is outside the section's range [" << r.min << ", "
       << r.max << "] (use --ignore-limits to evaluate anyway)";
    throw InputError(os.str());
  }
}
}  // namespace

Configuration configurationFromOptions(const Arm& arm, const std::vector<double>& kappa,
                                       const std::vector<double>& length,
                                       const std::vector<double>& phi, bool ignore_limits) {
  const int n = arm.sectionCount();
  requireCount(kappa, n, "--kappa", arm);
  requireCount(length, n, "--length", arm);
  if (!phi.empty()) requireCount(phi, n, "--phi", arm);
  requireFinite(kappa, "--kappa");
  requireFinite(length, "--length");
  requireFinite(phi, "--phi");
  Configuration q(n);
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    q.kappa[i] = kappa[k];
    q.length[i] = length[k];
    q.phi[i] = phi.empty() ? 0.0 : phi[k];
    if (q.length[i] < 0.0) {
      throw InputError("--length[" + std::to_string(i) + "]: length must not be negative");
    }
    if (!ignore_limits) {
      requireInRange(q.kappa[i], arm.section(i).kappa, "--kappa", k);
      requireInRange(q.length[i], arm.section(i).length, "--length", k);
      requireInRange(q.phi[i], arm.section(i).phi.value_or(Range{0.0, 0.0}), "--phi", k);
    }
  }
  return q;
}

namespace {
std::vector<std::pair<int, CommandAdder>>& registry() {
  static std::vector<std::pair<int, CommandAdder>> commands;
  return commands;
}
}  // namespace

CommandRegistration::CommandRegistration(int order, CommandAdder adder) {
  registry().emplace_back(order, adder);
}

std::vector<CommandAdder> registeredCommands() {
  auto sorted = registry();
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CommandAdder> out;
  for (const auto& entry : sorted) out.push_back(entry.second);
  return out;
}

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

std::vector<Configuration> readConfigurations(const std::string& path, const Arm& arm) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open configurations file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // parse errors, and numbers beyond double
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw InputError(path + ": malformed JSON: " + what);
  }
  // `cgrasp plan --json` output carries its path under "path".
  if (j.is_object() && j.contains("path")) j = nlohmann::json(j["path"]);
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

nlohmann::json toJson(const Eigen::Vector2d& p) {
  return nlohmann::json::array({p.x(), p.y()});
}

}  // namespace cgrasp::cli
