/// \file SimulatedArm.h
/// An ArmInterface over a SimulatedController in the same process: the §8 controller's
/// rules and the simulated actuators without a socket. read() at time t advances the
/// simulation to t and reports one STATE, so the arm runs in whatever time the caller's
/// clock keeps (real time, or simulated time as fast as the host can go).
#pragma once

#include "cgrasp/hw/ArmInterface.h"
#include "cgrasp/hw/SimulatedController.h"

namespace cgrasp {

class SimulatedArm : public ArmInterface {
 public:
  /// The arm at rest at `start`; the default is the middle of every range.
  explicit SimulatedArm(const Arm& arm, std::optional<Configuration> start = std::nullopt,
                        GateOptions options = {});

  SimulatedController& controller() { return controller_; }

 protected:
  HardwareStatus doRead(double time, double period, std::vector<ArmState>& out) override;
  HardwareStatus doWrite(const ArmCommand& command, double time, double period) override;

 private:
  SimulatedController controller_;
};

}  // namespace cgrasp
