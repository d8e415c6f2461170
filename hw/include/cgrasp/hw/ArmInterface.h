/// \file ArmInterface.h
/// The hardware interface of a continuum arm, in ros2_control's terms
/// (hardware_interface::SystemInterface): a lifecycle, state interfaces that read() fills
/// with the measured configuration, and command interfaces that write() sends.
///
/// | ros2_control                     | ArmInterface                                   |
/// |----------------------------------|------------------------------------------------|
/// | on_configure / on_activate       | configure() / activate() (onConfigure, ...)    |
/// | on_deactivate / on_error         | deactivate() / onError(reason)                 |
/// | read(time, period)               | read(time, period): appends to states()        |
/// | write(time, period)              | write(time, period): sends command()           |
/// | state interfaces "kappa_i" ...   | ArmState::q.kappa[i], length[i], phi[i], flags |
/// | command interfaces "kappa_i" ... | ArmCommand::q                                  |
/// | return_type::OK / ERROR          | HardwareStatus (with the reason)               |
///
/// A ros2_control plugin wraps one ArmInterface: its export_state_interfaces() points at
/// the latest state's fields, its export_command_interfaces() at command().q, and each
/// callback forwards to the method of the same name (docs/HARDWARE.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// The result of a hardware call: OK, or ERROR with a one-line reason.
class HardwareStatus {
 public:
  static HardwareStatus ok() { return HardwareStatus(); }
  static HardwareStatus error(std::string reason) { return HardwareStatus(std::move(reason)); }
  bool isOk() const { return !failed_; }
  const std::string& reason() const { return reason_; }

 private:
  HardwareStatus() = default;
  explicit HardwareStatus(std::string reason) : failed_(true), reason_(std::move(reason)) {}
  bool failed_ = false;
  std::string reason_;
};

/// Lifecycle states of a hardware component (ros2_control's managed node states).
enum class LifecycleState { kUnconfigured, kInactive, kActive, kError };

/// Human-readable name of a lifecycle state.
const char* toString(LifecycleState state);

/// One measured state of the arm: the state interfaces.
struct ArmState {
  double arm_time = 0.0;  ///< the controller's clock, s
  double received = 0.0;  ///< the reader's clock when it arrived, s
  uint32_t seq = 0;       ///< seq of the last setpoint the arm accepted (0: none yet)
  uint16_t flags = 0;     ///< wire::StateFlag bits (ACTIVE, HOLDING, REJECTED, FAULT)
  Configuration q;        ///< measured kappa, length, phi of every section
};

/// The command interfaces: what the next write() sends.
struct ArmCommand {
  enum class Kind { kNone, kSetpoint, kStop };
  Kind kind = Kind::kNone;
  uint32_t seq = 0;   ///< the host's message counter (CONVENTIONS.md §8)
  double time = 0.0;  ///< the setpoint's time on the trajectory, s
  Configuration q;    ///< setpoint (ignored for a STOP)
};

/// A continuum arm behind a ros2_control-style lifecycle.
///
/// read() and write() are valid in the inactive and active states; write() of a setpoint
/// only when active (a STOP is always allowed, so that an abort can stop the arm). A
/// failing callback moves the component to kError and calls onError(), which must leave
/// the arm safe (a real arm is sent STOP).
class ArmInterface {
 public:
  explicit ArmInterface(Arm arm) : arm_(std::move(arm)) {}
  virtual ~ArmInterface() = default;
  ArmInterface(const ArmInterface&) = delete;
  ArmInterface& operator=(const ArmInterface&) = delete;

  HardwareStatus configure();   ///< unconfigured -> inactive
  HardwareStatus activate();    ///< inactive -> active
  HardwareStatus deactivate();  ///< active -> inactive
  LifecycleState lifecycleState() const { return state_; }

  /// Collects every state the arm reported since the previous read (oldest first) into
  /// states(); `time` is the caller's clock, stored as ArmState::received.
  HardwareStatus read(double time, double period);
  /// Sends command() (nothing for Kind::kNone).
  HardwareStatus write(double time, double period);

  /// The states collected by the last read(), oldest first; possibly none.
  const std::vector<ArmState>& states() const { return states_; }
  /// The newest state ever read.
  const std::optional<ArmState>& latestState() const { return latest_; }
  ArmCommand& command() { return command_; }
  const Arm& arm() const { return arm_; }

 protected:
  virtual HardwareStatus onConfigure() { return HardwareStatus::ok(); }
  virtual HardwareStatus onActivate() { return HardwareStatus::ok(); }
  virtual HardwareStatus onDeactivate() { return HardwareStatus::ok(); }
  /// Makes the arm safe after a failure; must not throw.
  virtual void onError(const std::string& reason) { (void)reason; }
  /// Appends the states that arrived since the last call to `out`.
  virtual HardwareStatus doRead(double time, double period, std::vector<ArmState>& out) = 0;
  virtual HardwareStatus doWrite(const ArmCommand& command, double time, double period) = 0;

 private:
  HardwareStatus fail(HardwareStatus status);
  /// Runs `callback` and moves to `to` when `allowed` in the current state.
  HardwareStatus transition(const char* name, bool allowed, LifecycleState to,
                            HardwareStatus (ArmInterface::*callback)());
  Arm arm_;
  LifecycleState state_ = LifecycleState::kUnconfigured;
  std::vector<ArmState> states_;
  std::optional<ArmState> latest_;
  ArmCommand command_;
};

}  // namespace cgrasp
