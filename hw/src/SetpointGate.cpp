#include "cgrasp/hw/SetpointGate.h"

#include <cmath>

#include "cgrasp/hw/TrajectoryCheck.h"

namespace cgrasp {

namespace {
// Rounding in the sender's interpolation must not turn an exact-rate setpoint into a
// rejection.
constexpr double kAbsoluteSlack = 1e-9;
}  // namespace

SetpointGate::SetpointGate(const Arm& arm, GateOptions options)
    : arm_(arm), options_(options), last_q_(arm.midConfiguration()) {}

bool SetpointGate::withinRates(const Configuration& from, const Configuration& to, double seconds,
                               std::string* reason) const {
  const std::string why =
      rateViolation(arm_, from, to, seconds, 1.0 + options_.rate_slack, kAbsoluteSlack);
  if (reason && !why.empty()) *reason = why;
  return why.empty();
}

SetpointVerdict SetpointGate::onSetpoint(const wire::Message& setpoint,
                                         const Configuration& measured, double now,
                                         std::string* reason) {
  const Configuration& q = setpoint.q;
  const bool starts_session = !in_session_;
  if (!starts_session && setpoint.seq <= last_seq_) return SetpointVerdict::kIgnored;
  auto reject = [&](const std::string& why) {
    rejected_ = true;
    if (reason) *reason = why;
    return SetpointVerdict::kRejected;
  };
  if (q.sections() != arm_.sectionCount()) return reject("wrong section count");
  for (int i = 0; i < q.sections(); ++i) {
    if (!std::isfinite(q.kappa[i]) || !std::isfinite(q.length[i]) || !std::isfinite(q.phi[i]))
      return reject("section " + std::to_string(i) + ": a value is not finite");
  }
  if (!std::isfinite(setpoint.time)) return reject("time is not finite");
  if (!arm_.admits(q, 1e-9)) return reject("outside the arm's ranges");
  std::string why;
  if (starts_session || fresh_) {
    if (!withinRates(measured, q, options_.first_setpoint_reach, &why))
      return reject("first setpoint too far from the arm: " + why);
  } else if (!withinRates(last_q_, q, setpoint.time - last_time_, &why)) {
    return reject(why);
  }
  in_session_ = true;
  fresh_ = false;
  active_ = true;
  last_seq_ = setpoint.seq;
  last_time_ = setpoint.time;
  last_accept_ = now;
  last_q_ = q;
  return SetpointVerdict::kAccepted;
}

void SetpointGate::onStop() {
  in_session_ = false;
  fresh_ = true;
  active_ = false;
}

bool SetpointGate::tick(double now) {
  if (active_ && now - last_accept_ > options_.watchdog) {
    active_ = false;
    fresh_ = true;
    return true;
  }
  return false;
}

uint16_t SetpointGate::takeFlags() {
  uint16_t flags = active_ ? wire::kActive : wire::kHolding;
  if (rejected_) flags |= wire::kRejected;
  if (fault_) flags |= wire::kFault;
  rejected_ = false;
  return flags;
}

}  // namespace cgrasp
