/// \file CliSupport.h
/// Shared plumbing of the cgrasp subcommands: exit codes, JSON output, input checks.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/kinematics/ConfigurationFile.h"

namespace cgrasp::cli {

/// Exit codes of CONVENTIONS.md §5.
enum ExitCode : int { kSolved = 0, kNoSolution = 1, kBadInput = 2 };

/// A subcommand body: runs after parsing and returns the exit code.
using CommandBody = std::function<int()>;

/// Registers `body` to run when `command` was given; `*result` receives its exit code.
void bind(CLI::App* command, int* result, CommandBody body);

/// Prints JSON (indented when `pretty`) on stdout.
void printJson(const nlohmann::json& j, bool pretty = false);

/// A CLI11 check for a seed (an unsigned integer): names the option and the value, where
/// CLI11 would wrap "-1" round to 2^64 - 1.
CLI::Validator seedValidator();
/// Throws InputError "<option>: <output> is also the <input> it reads" when an output file
/// already exists as one of the inputs (a report written over its own plan, an overlay
/// over its depth frame). `outputs` pairs an option with a path, `inputs` a description
/// with a path; empty paths are skipped.
void requireDistinctOutputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                            const std::vector<std::pair<std::string, std::string>>& inputs);
/// A CLI11 check that the value is a finite number in [lo, hi], naming option and value
/// (CLI::Range lets NaN through: every comparison with it is false).
CLI::Validator rangeOf(double lo, double hi);

/// Requires every value to be finite; names the option and index on failure.
void requireFinite(const std::vector<double>& values, const std::string& option);

/// A configuration from --kappa/--length (and --phi) values, checked against the arm:
/// counts must equal the section count; values must be inside the ranges unless
/// `ignore_limits`. Throws InputError naming the option and value; the options are
/// `prefix` + "kappa", "length", "phi" ("--start-" for --start-kappa, say).
Configuration configurationFromOptions(const Arm& arm, const std::vector<double>& kappa,
                                       const std::vector<double>& length,
                                       const std::vector<double>& phi, bool ignore_limits,
                                       const std::string& prefix = "--");

nlohmann::json toJson(const Eigen::Vector2d& p);
/// {"kappa": [...], "length": [...]}, as paths are written (CONVENTIONS.md §6).
nlohmann::json toJson(const Configuration& q);

/// Adds one subcommand to the app; `*result` receives its exit code when it runs.
using CommandAdder = void (*)(CLI::App& app, int* result);

/// Each subcommand's file registers itself with a static CommandRegistration, so that
/// adding a subcommand touches no other file. `order` sorts them in --help.
struct CommandRegistration {
  CommandRegistration(int order, CommandAdder adder);
};

/// Every registered subcommand, in order.
std::vector<CommandAdder> registeredCommands();

}  // namespace cgrasp::cli
