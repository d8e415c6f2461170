#include "cgrasp/hw/SimulatedArm.h"

namespace cgrasp {

SimulatedArm::SimulatedArm(const Arm& arm, std::optional<Configuration> start, GateOptions options)
    : ArmInterface(arm), controller_(arm, start.value_or(arm.midConfiguration()), 0.0, options) {}

HardwareStatus SimulatedArm::doRead(double time, double, std::vector<ArmState>& out) {
  const wire::Message m = controller_.tick(time);
  out.push_back(ArmState{m.time, time, m.seq, m.flags, m.q});
  return HardwareStatus::ok();
}

HardwareStatus SimulatedArm::doWrite(const ArmCommand& command, double time, double) {
  wire::Message m;
  m.type = command.kind == ArmCommand::Kind::kStop ? wire::MessageType::kStop
                                                   : wire::MessageType::kSetpoint;
  m.seq = command.seq;
  m.time = command.time;
  m.q = command.kind == ArmCommand::Kind::kStop ? Configuration(arm().sectionCount()) : command.q;
  controller_.receive(m, time);
  return HardwareStatus::ok();
}

}  // namespace cgrasp
