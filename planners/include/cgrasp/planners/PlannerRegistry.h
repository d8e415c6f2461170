/// \file PlannerRegistry.h
/// Planners by name, with parameters set by name, the way MoveIt's planner
/// configurations work: every stock OMPL geometric planner that needs nothing beyond a
/// SpaceInformation, plus cgrasp's own.
#pragma once

#include <ompl/base/Planner.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cgrasp {

/// Allocates a planner for a space.
using PlannerAllocator =
    std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;

/// Parameter assignments `name -> value`, as in `--param range=0.2`.
using PlannerParameters = std::map<std::string, std::string>;

class PlannerRegistry {
 public:
  /// The registry with every stock planner and cgrasp's planners.
  static PlannerRegistry& instance();

  /// Registers (or replaces) a planner under `name`.
  void add(const std::string& name, PlannerAllocator allocator);
  bool contains(const std::string& name) const;
  /// Every planner's name, sorted.
  std::vector<std::string> names() const;

  /// A new planner `name` with `parameters` applied through OMPL's ParamSet. Throws
  /// InputError for an unknown planner, an unknown parameter (listing the known ones) or
  /// a value the planner rejects or that lies outside the range it declares
  /// (getRangeSuggestion, "lo:step:hi"; integral when the range is).
  ompl::base::PlannerPtr allocate(const std::string& name,
                                  const ompl::base::SpaceInformationPtr& si,
                                  const PlannerParameters& parameters = {}) const;

 private:
  PlannerRegistry() = default;
  std::map<std::string, PlannerAllocator> allocators_;  ///< added ones; the stock ones are a table
};

/// Applies `parameters` to `planner` (see PlannerRegistry::allocate for the errors).
void setPlannerParameters(ompl::base::Planner& planner, const PlannerParameters& parameters);

/// Parses "name=value" strings (as given on a command line). Throws InputError.
PlannerParameters parsePlannerParameters(const std::vector<std::string>& assignments);

}  // namespace cgrasp
