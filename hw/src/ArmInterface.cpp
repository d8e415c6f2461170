#include "cgrasp/hw/ArmInterface.h"

namespace cgrasp {

const char* toString(LifecycleState state) {
  switch (state) {
    case LifecycleState::kUnconfigured:
      return "unconfigured";
    case LifecycleState::kInactive:
      return "inactive";
    case LifecycleState::kActive:
      return "active";
    case LifecycleState::kError:
      return "error";
  }
  return "unknown";
}

HardwareStatus ArmInterface::fail(HardwareStatus status) {
  state_ = LifecycleState::kError;
  onError(status.reason());
  return status;
}

HardwareStatus ArmInterface::transition(const char* name, bool allowed, LifecycleState to,
                                        HardwareStatus (ArmInterface::*callback)()) {
  if (!allowed)
    return HardwareStatus::error(std::string(name) + ": the arm is " + toString(state_));
  HardwareStatus s = (this->*callback)();
  if (!s.isOk()) return fail(std::move(s));
  state_ = to;
  return s;
}

HardwareStatus ArmInterface::configure() {
  return transition("configure",
                    state_ == LifecycleState::kUnconfigured || state_ == LifecycleState::kError,
                    LifecycleState::kInactive, &ArmInterface::onConfigure);
}

HardwareStatus ArmInterface::activate() {
  return transition("activate", state_ == LifecycleState::kInactive, LifecycleState::kActive,
                    &ArmInterface::onActivate);
}

HardwareStatus ArmInterface::deactivate() {
  return transition("deactivate", state_ == LifecycleState::kActive, LifecycleState::kInactive,
                    &ArmInterface::onDeactivate);
}

HardwareStatus ArmInterface::read(double time, double period) {
  states_.clear();
  if (state_ != LifecycleState::kActive && state_ != LifecycleState::kInactive) {
    return HardwareStatus::error(std::string("read: the arm is ") + toString(state_));
  }
  HardwareStatus s = doRead(time, period, states_);
  if (!s.isOk()) return fail(std::move(s));
  for (ArmState& st : states_) st.received = time;
  if (!states_.empty()) latest_ = states_.back();
  return s;
}

HardwareStatus ArmInterface::write(double time, double period) {
  const bool stop = command_.kind == ArmCommand::Kind::kStop;
  if (command_.kind == ArmCommand::Kind::kNone) return HardwareStatus::ok();
  const bool allowed =
      state_ == LifecycleState::kActive || (stop && state_ != LifecycleState::kUnconfigured);
  if (!allowed) {
    return HardwareStatus::error(std::string("write: the arm is ") + toString(state_));
  }
  HardwareStatus s = doWrite(command_, time, period);
  if (!s.isOk()) return fail(std::move(s));
  return s;
}

}  // namespace cgrasp
