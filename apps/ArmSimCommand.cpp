// cgrasp arm-sim: an arm controller that speaks the wire protocol (CONVENTIONS.md §8)
// over a simulated arm, until SIGINT or SIGTERM; then it prints its counters.
#include <iostream>

#include "CliSupport.h"
#include "SignalStop.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/UdpArmController.h"
#include "cgrasp/kinematics/ArmFile.h"

namespace cgrasp::cli {

namespace {
struct ArmSimOptions {
  std::string arm = "octarm";
  std::string udp;
  std::vector<double> start_kappa, start_length;
  double tick = 0.01;
  double watchdog = 0.1;
  bool json = false;
};

int runArmSim(const ArmSimOptions& o) {
  const Arm arm = loadArm(o.arm);
  const UdpEndpoint listen = parseUdpEndpoint(o.udp, "--udp", true);
  if (!(o.tick > 0.0 && o.tick <= 1.0)) throw InputError("--tick: expected 0 < tick <= 1 s");
  if (!(o.watchdog > o.tick)) throw InputError("--watchdog: must be longer than --tick");
  Configuration start = arm.midConfiguration();
  if (!o.start_kappa.empty() || !o.start_length.empty()) {
    start = configurationFromOptions(arm, o.start_kappa, o.start_length, {}, false, "--start-");
  }
  UdpArmControllerOptions options;
  options.tick = o.tick;
  options.gate.watchdog = o.watchdog;
  UdpArmController controller(arm, listen, start, options);
  SignalStop signals;
  std::cerr << "cgrasp arm-sim: " << arm.name() << " listening on " << controller.local().toString()
            << ", tick " << o.tick << " s; SIGINT or SIGTERM stops it" << std::endl;
  controller.run(SignalStop::flag());
  const ControllerCounters c = controller.counters();
  if (o.json) {
    printJson({{"received", c.received},
               {"accepted", c.accepted},
               {"rejected", c.rejected},
               {"ignored", c.ignored},
               {"malformed", c.malformed},
               {"stops", c.stops},
               {"watchdog_holds", c.watchdog_holds},
               {"states", c.states}});
  } else {
    std::cout << "received " << c.received << ", accepted " << c.accepted << ", rejected "
              << c.rejected << ", ignored (late or repeated) " << c.ignored << ", malformed "
              << c.malformed << ", stops " << c.stops << ", watchdog holds " << c.watchdog_holds
              << '\n';
  }
  return kSolved;
}

void addArmSimCommand(CLI::App& app, int* result) {
  auto o = std::make_shared<ArmSimOptions>();
  CLI::App* cmd = app.add_subcommand(
      "arm-sim", "Run a simulated arm controller speaking the UDP wire protocol (§8)");
  cmd->add_option("--arm", o->arm, "Built-in arm name or arm file")->capture_default_str();
  cmd->add_option("--udp", o->udp, "HOST:PORT to listen on (port 0: any free port)")->required();
  cmd->add_option("--start-kappa", o->start_kappa, "Start curvatures (default: mid-range)")
      ->expected(1, kMaxSections);
  cmd->add_option("--start-length", o->start_length, "Start lengths (default: mid-range)")
      ->expected(1, kMaxSections);
  cmd->add_option("--tick", o->tick, "Controller tick, s")
      ->check(rangeOf(1e-4, 1.0))
      ->capture_default_str();
  cmd->add_option("--watchdog", o->watchdog, "Hold after this long without a setpoint, s")
      ->check(rangeOf(1e-3, 60.0))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the counters as JSON");
  bind(cmd, result, [o]() { return runArmSim(*o); });
}
const CommandRegistration registration(31, addArmSimCommand);
}  // namespace

}  // namespace cgrasp::cli
