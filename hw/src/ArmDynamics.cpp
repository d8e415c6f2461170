#include "cgrasp/hw/ArmDynamics.h"

#include <algorithm>
#include <cmath>

namespace cgrasp {

namespace {
// Substeps bound the error of applying the rate limit once per step.
constexpr double kMaxStep = 1e-3;

double approach(double value, double target, double time_constant, double rate, double dt) {
  // Exact first-order response over dt, then clipped to what the rate allows.
  const double gain = time_constant > 0.0 ? -std::expm1(-dt / time_constant) : 1.0;
  const double change = std::clamp(gain * (target - value), -rate * dt, rate * dt);
  return value + change;
}
}  // namespace

ArmDynamics::ArmDynamics(const Arm& arm, const Configuration& initial, double time)
    : arm_(arm), measured_(initial), time_(time) {
  targets_.emplace_back(time, initial);
  for (const SectionSpec& s : arm_.sections())
    longest_dead_time_ = std::max(longest_dead_time_, s.dead_time);
}

void ArmDynamics::setTarget(const Configuration& target, double time) {
  targets_.emplace_back(std::max(time, targets_.back().first), target);
  // Keep the newest target that every section's dead time still needs, drop the rest.
  while (targets_.size() > 1 && targets_[1].first <= time_ - longest_dead_time_)
    targets_.pop_front();
}

void ArmDynamics::hold() {
  targets_.clear();
  targets_.emplace_back(time_, measured_);
}

const Configuration& ArmDynamics::targetAt(int i, double t) const {
  const double effective = t - arm_.section(i).dead_time;
  const Configuration* best = &targets_.front().second;
  for (const auto& entry : targets_) {
    if (entry.first > effective) break;
    best = &entry.second;
  }
  return *best;
}

void ArmDynamics::step(double dt) {
  const double t = time_ + dt;
  for (int i = 0; i < arm_.sectionCount(); ++i) {
    const SectionSpec& s = arm_.section(i);
    const Configuration& target = targetAt(i, t);
    measured_.kappa[i] =
        approach(measured_.kappa[i], target.kappa[i], s.time_constant, s.kappa_rate, dt);
    measured_.length[i] =
        approach(measured_.length[i], target.length[i], s.time_constant, s.length_rate, dt);
    // phi turns the shorter way round.
    const double phi_target = measured_.phi[i] + wrapAngle(target.phi[i] - measured_.phi[i]);
    measured_.phi[i] = approach(measured_.phi[i], phi_target, s.time_constant, s.phi_rate, dt);
  }
  time_ = t;
}

void ArmDynamics::advance(double time) {
  if (!(time > time_)) return;
  if (stuck_) {
    time_ = time;
    return;
  }
  const double span = time - time_;
  const int steps = static_cast<int>(std::min(std::ceil(span / kMaxStep), 1e6));
  const double dt = span / steps;
  for (int k = 0; k < steps; ++k) step(dt);
  time_ = time;
  while (targets_.size() > 1 && targets_[1].first <= time_ - longest_dead_time_)
    targets_.pop_front();
}

}  // namespace cgrasp
