#include "CliSupport.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cgrasp/common/InputError.h"

namespace cgrasp::cli {

void bind(CLI::App* command, int* result, CommandBody body) {
  command->callback([result, body = std::move(body)]() { *result = body(); });
}

void printJson(const nlohmann::json& j, bool pretty) {
  std::cout << (pretty ? j.dump(2) : j.dump()) << '\n';
}

void requireDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                            const std::vector<std::pair<std::string, std::string>>& inputs) {
  std::error_code ec;
  for (const auto& [option, output] : outputs) {
    if (output.empty()) continue;
    for (const auto& [what, input] : inputs) {
      if (!input.empty() && std::filesystem::equivalent(output, input, ec) && !ec) {
        throw InputError(option + ": " + output + " is also the " + what +
                         " it reads; write it elsewhere");
      }
    }
  }
}

CLI::Validator rangeOf(double lo, double hi) {
  std::ostringstream description;
  description << "in [" << lo << ", " << hi << "]";
  return CLI::Validator(
      [lo, hi](const std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end != text.c_str() && *end == '\0';
        if (number && std::isfinite(v) && v >= lo && v <= hi) return std::string();
        std::ostringstream message;
        message << "expected a number in [" << lo << ", " << hi << "], got " << text;
        return message.str();
      },
      description.str());
}

CLI::Validator seedValidator() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            std::all_of(text.begin(), text.end(),
                                        [](unsigned char c) { return std::isdigit(c) != 0; });
        return digits ? std::string() : "expected a non-negative integer, got " + text;
      },
      "UINT");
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

}  // namespace

Configuration configurationFromOptions(const Arm& arm, const std::vector<double>& kappa,
                                       const std::vector<double>& length,
                                       const std::vector<double>& phi, bool ignore_limits,
                                       const std::string& prefix) {
  const int n = arm.sectionCount();
  const std::string k_opt = prefix + "kappa", s_opt = prefix + "length", p_opt = prefix + "phi";
  requireCount(kappa, n, k_opt, arm);
  requireCount(length, n, s_opt, arm);
  if (!phi.empty()) requireCount(phi, n, p_opt, arm);
  requireFinite(kappa, k_opt);
  requireFinite(length, s_opt);
  requireFinite(phi, p_opt);
  Configuration q(n);
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    q.kappa[i] = kappa[k];
    q.length[i] = length[k];
    q.phi[i] = phi.empty() ? 0.0 : phi[k];
    if (q.length[i] < 0.0) {
      throw InputError(s_opt + "[" + std::to_string(i) + "]: length must not be negative");
    }
  }
  const std::string why = ignore_limits ? std::string() : arm.violation(q, 1e-12);
  if (!why.empty()) {
    // Plain --kappa/--length are fk's, the one command with --ignore-limits; a start
    // configuration must be inside the ranges.
    throw InputError(prefix + why +
                     (prefix == "--" ? " (use --ignore-limits to evaluate anyway)" : ""));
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

nlohmann::json toJson(const Eigen::Vector2d& p) {
  return nlohmann::json::array({p.x(), p.y()});
}

nlohmann::json toJson(const Configuration& q) {
  nlohmann::json kappa = nlohmann::json::array(), length = nlohmann::json::array();
  for (int i = 0; i < q.sections(); ++i) {
    kappa.push_back(q.kappa[i]);
    length.push_back(q.length[i]);
  }
  return {{"kappa", kappa}, {"length", length}};
}

}  // namespace cgrasp::cli
