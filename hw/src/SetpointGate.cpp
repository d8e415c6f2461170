#include "cgrasp/hw/SetpointGate.h"

#include <cmath>
#include <sstream>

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
  const double allowance = (1.0 + options_.rate_slack) * std::max(seconds, 0.0);
  for (int i = 0; i < arm_.sectionCount(); ++i) {
    const SectionSpec& s = arm_.section(i);
    const double changes[3] = {to.kappa[i] - from.kappa[i], to.length[i] - from.length[i],
                               wrapAngle(to.phi[i] - from.phi[i])};
    const double rates[3] = {s.kappa_rate, s.length_rate, s.phi_rate};
    const char* names[3] = {"kappa", "length", "phi"};
    for (int v = 0; v < 3; ++v) {
      if (std::abs(changes[v]) > rates[v] * allowance + kAbsoluteSlack) {
        if (reason) {
          std::ostringstream os;
          os << names[v] << "[" << i << "] changes by " << changes[v] << " in " << seconds
             << " s, beyond its rate " << rates[v];
          *reason = os.str();
        }
        return false;
      }
    }
  }
  return true;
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
