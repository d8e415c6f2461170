/// \file SimulatedController.h
/// An arm controller over simulated actuators: the rules of SetpointGate driving an
/// ArmDynamics plant, with the counters a lab reads off its real-time box. It is the
/// transport-free core of both `cgrasp arm-sim` (over UDP) and SimulatedArm (in process).
#pragma once

#include <cstdint>

#include "cgrasp/hw/ArmDynamics.h"
#include "cgrasp/hw/SetpointGate.h"
#include "cgrasp/hw/WireProtocol.h"

namespace cgrasp {

/// What the controller has seen since it started.
struct ControllerCounters {
  uint64_t received = 0;        ///< datagrams (or messages) that arrived
  uint64_t accepted = 0;        ///< SETPOINTs accepted
  uint64_t rejected = 0;        ///< SETPOINTs refused (REJECTED)
  uint64_t ignored = 0;         ///< late or repeated SETPOINTs
  uint64_t malformed = 0;       ///< dropped: wrong size, magic, version, type, N or CRC
  uint64_t stops = 0;           ///< STOPs
  uint64_t watchdog_holds = 0;  ///< holds started by the watchdog
  uint64_t states = 0;          ///< STATEs produced (one per tick; sent once there is a peer)
};

class SimulatedController {
 public:
  /// The arm at rest at `start` at controller time `now`.
  SimulatedController(const Arm& arm, const Configuration& start, double now = 0.0,
                      GateOptions options = {});

  /// Handles one decoded message that arrived at controller time `now`.
  SetpointVerdict receive(const wire::Message& message, double now);
  /// Counts a datagram that did not decode.
  void countMalformed() {
    ++counters_.received;
    ++counters_.malformed;
  }
  /// Advances the actuators and the watchdog to `now` and returns the STATE to send.
  wire::Message tick(double now);

  const ControllerCounters& counters() const { return counters_; }
  const Configuration& measured() const { return dynamics_.measured(); }
  ArmDynamics& dynamics() { return dynamics_; }
  SetpointGate& gate() { return gate_; }

 private:
  ArmDynamics dynamics_;
  SetpointGate gate_;
  ControllerCounters counters_;
};

}  // namespace cgrasp
