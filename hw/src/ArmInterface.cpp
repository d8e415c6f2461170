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

HardwareStatus ArmInterface::configure() {
  if (state_ != LifecycleState::kUnconfigured && state_ != LifecycleState::kError) {
    return HardwareStatus::error(std::string("configure: the arm is ") + toString(state_));
  }
  HardwareStatus s = onConfigure();
  if (!s.isOk()) return fail(std::move(s));
  state_ = LifecycleState::kInactive;
  return s;
}

HardwareStatus ArmInterface::activate() {
  if (state_ != LifecycleState::kInactive) {
    return HardwareStatus::error(std::string("activate: the arm is ") + toString(state_));
  }
  HardwareStatus s = onActivate();
  if (!s.isOk()) return fail(std::move(s));
  state_ = LifecycleState::kActive;
  return s;
}

HardwareStatus ArmInterface::deactivate() {
  if (state_ != LifecycleState::kActive) {
    return HardwareStatus::error(std::string("deactivate: the arm is ") + toString(state_));
  }
  HardwareStatus s = onDeactivate();
  if (!s.isOk()) return fail(std::move(s));
  state_ = LifecycleState::kInactive;
  return s;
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
