#include "cgrasp/hw/SimulatedController.h"

namespace cgrasp {

SimulatedController::SimulatedController(const Arm& arm, const Configuration& start, double now,
                                         GateOptions options)
    : dynamics_(arm, start, now), gate_(arm, options) {}

SetpointVerdict SimulatedController::receive(const wire::Message& message, double now) {
  ++counters_.received;
  dynamics_.advance(now);
  if (message.type == wire::MessageType::kStop) {
    ++counters_.stops;
    gate_.onStop();
    dynamics_.hold();
    return SetpointVerdict::kIgnored;
  }
  if (message.type != wire::MessageType::kSetpoint) {
    // A STATE sent to a controller is not for it.
    ++counters_.malformed;
    return SetpointVerdict::kIgnored;
  }
  const SetpointVerdict verdict = gate_.onSetpoint(message, dynamics_.measured(), now);
  switch (verdict) {
    case SetpointVerdict::kAccepted:
      ++counters_.accepted;
      dynamics_.setTarget(message.q, now);
      break;
    case SetpointVerdict::kRejected:
      ++counters_.rejected;
      break;
    case SetpointVerdict::kIgnored:
      ++counters_.ignored;
      break;
  }
  return verdict;
}

wire::Message SimulatedController::tick(double now) {
  dynamics_.advance(now);
  if (gate_.tick(now)) {
    ++counters_.watchdog_holds;
    dynamics_.hold();
  }
  wire::Message state;
  state.type = wire::MessageType::kState;
  state.seq = gate_.lastAcceptedSeq();
  state.flags = gate_.takeFlags();
  state.time = now;
  state.q = dynamics_.measured();
  ++counters_.states;
  return state;
}

}  // namespace cgrasp
