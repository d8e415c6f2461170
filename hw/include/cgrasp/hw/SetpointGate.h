/// \file SetpointGate.h
/// The arm controller's side of CONVENTIONS.md §8: which SETPOINTs it accepts, when a
/// session starts and ends, and its watchdog. Pure logic on messages and times, so that
/// the UDP controller (`cgrasp arm-sim`), the in-process SimulatedArm and a user's own
/// controller share one reading of the rules.
#pragma once

#include <cstdint>
#include <string>

#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/Arm.h"

namespace cgrasp {

/// The controller's tunables; the defaults are §8's.
struct GateOptions {
  double watchdog = 0.1;              ///< s without an accepted SETPOINT while ACTIVE -> HOLDING
  double rate_slack = 0.05;           ///< fraction by which a setpoint may exceed the rates
  double first_setpoint_reach = 2.0;  ///< s of rate the first setpoint may be away
};

/// What became of one SETPOINT.
enum class SetpointVerdict {
  kAccepted,
  kIgnored,   ///< late or repeated seq within the session: dropped without REJECTED
  kRejected,  ///< refused: not finite, out of range, or too fast; flagged REJECTED
};

class SetpointGate {
 public:
  explicit SetpointGate(const Arm& arm, GateOptions options = {});

  /// Judges a SETPOINT that arrived at controller time `now` with the arm at `measured`.
  /// On kRejected, `reason` (if given) says which variable broke which rule.
  SetpointVerdict onSetpoint(const wire::Message& setpoint, const Configuration& measured,
                             double now, std::string* reason = nullptr);
  /// A STOP: the session ends and the arm holds.
  void onStop();
  /// Runs the watchdog at controller time `now`; true when it has just started a hold.
  bool tick(double now);

  /// The flags of the next STATE; clears REJECTED, which covers one STATE period.
  uint16_t takeFlags();
  bool active() const { return active_; }
  /// seq of the last accepted SETPOINT (0: none yet).
  uint32_t lastAcceptedSeq() const { return last_seq_; }
  /// The last accepted setpoint (valid once lastAcceptedSeq() > 0).
  const Configuration& target() const { return last_q_; }
  /// Fault injection: FAULT is set in every STATE from now on.
  void setFault(bool fault) { fault_ = fault; }

 private:
  /// True when every variable of `to` is within `seconds` of rate (with the slack) of
  /// `from`; else names the first that is not.
  bool withinRates(const Configuration& from, const Configuration& to, double seconds,
                   std::string* reason) const;

  Arm arm_;
  GateOptions options_;
  bool in_session_ = false;
  bool fresh_ = true;  ///< the next accepted setpoint starts from the measured state
  bool active_ = false;
  bool rejected_ = false;
  bool fault_ = false;
  uint32_t last_seq_ = 0;
  double last_time_ = 0.0;    ///< trajectory time of the last accepted setpoint
  double last_accept_ = 0.0;  ///< controller time it was accepted
  Configuration last_q_;
};

}  // namespace cgrasp
