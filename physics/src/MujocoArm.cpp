#include "cgrasp/physics/MujocoArm.h"

#include <algorithm>

namespace cgrasp {

MujocoArm::MujocoArm(const Arm& arm, MujocoModel& model, GateOptions options)
    : ArmInterface(arm), model_(model), gate_(arm, options) {
  // One dead time for the whole arm: the sections share one valve manifold, and a
  // setpoint is one message (the largest section's delay is the safe reading).
  for (const auto& sec : arm.sections()) dead_time_ = std::max(dead_time_, sec.dead_time);
}

void MujocoArm::advanceTo(double time) {
  const double dt = model_.timestep();
  // Half a step of tolerance: the clock is a sum of steps, never exactly `time`.
  while (model_.time() + 0.5 * dt <= time) {
    while (!pending_.empty() && pending_.front().due <= model_.time() + 1e-12) {
      model_.setArmTarget(pending_.front().q);
      pending_.pop_front();
    }
    model_.step();
    if (observer_) observer_();
  }
}

void MujocoArm::holdAt(const Configuration& q) {
  pending_.clear();
  model_.setArmTarget(q);
}

HardwareStatus MujocoArm::doRead(double time, double, std::vector<ArmState>& out) {
  advanceTo(time);
  // A pneumatic arm holds by keeping its pressures: the servos keep the last setpoint
  // (holding the measured shape instead would release the grip a wrap builds up).
  if (gate_.tick(model_.time())) pending_.clear();
  out.push_back(ArmState{model_.time(), time, gate_.lastAcceptedSeq(), gate_.takeFlags(),
                         model_.armConfiguration()});
  return HardwareStatus::ok();
}

HardwareStatus MujocoArm::doWrite(const ArmCommand& command, double time, double) {
  advanceTo(time);
  if (command.kind == ArmCommand::Kind::kStop) {
    gate_.onStop();
    // Hold what the servos were last told: the model keeps its last setpoint.
    pending_.clear();
    return HardwareStatus::ok();
  }
  wire::Message m;
  m.type = wire::MessageType::kSetpoint;
  m.seq = command.seq;
  m.time = command.time;
  m.q = command.q;
  if (gate_.onSetpoint(m, model_.armConfiguration(), model_.time()) == SetpointVerdict::kAccepted) {
    pending_.push_back(Pending{model_.time() + dead_time_, command.q});
  }
  return HardwareStatus::ok();
}

}  // namespace cgrasp
