// cgrasp planners: the planner names `plan` and `bench` accept, with their parameters.
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>
#include <iostream>

#include "CliSupport.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/planners/PlannerRegistry.h"
#include "cgrasp/state_spaces/ContinuumStateSpace.h"

namespace cgrasp::cli {

namespace {
int runPlanners(bool json) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto space = std::make_shared<ContinuumStateSpace>(loadArm("octarm"));
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([](const ompl::base::State*) { return true; });
  si->setup();
  nlohmann::json out = nlohmann::json::object();
  for (const auto& name : PlannerRegistry::instance().names()) {
    const auto planner = PlannerRegistry::instance().allocate(name, si);
    std::map<std::string, std::string> params;
    planner->params().getParams(params);
    out[name] = params;
    if (!json) {
      std::cout << name;
      for (const auto& [k, v] : params) std::cout << "  " << k << "=" << v;
      std::cout << '\n';
    }
  }
  if (json) printJson(out);
  return kSolved;
}

void addPlannersCommand(CLI::App& app, int* result) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("planners", "List planners and their parameters");
  cmd->add_flag("--json", *json, "Print JSON");
  bind(cmd, result, [json]() { return runPlanners(*json); });
}
const CommandRegistration registration(40, addPlannersCommand);
}  // namespace

}  // namespace cgrasp::cli
