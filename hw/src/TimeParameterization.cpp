#include "cgrasp/hw/TimeParameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <tuple>
#include <utility>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/TrajectoryFollower.h"

namespace cgrasp {

namespace {
std::vector<SectionRateLimits> limitsFromArm(const Arm& arm, double ramp_time) {
  if (!(ramp_time > 0.0) || !std::isfinite(ramp_time)) {
    throw InputError("ramp time must be a positive number of seconds");
  }
  std::vector<SectionRateLimits> out;
  for (const SectionSpec& s : arm.sections()) {
    out.push_back({s.kappa_rate, s.length_rate, s.phi_rate, s.kappa_rate / ramp_time,
                   s.length_rate / ramp_time, s.phi_rate / ramp_time});
  }
  return out;
}

// m/s: half the tracking limit per the slowest section's lag, so that a tip commanded this
// fast trails by half the limit; infinite for an arm without lag.
double tipSpeedFor(const Arm& arm, double tracking_limit) {
  if (!(tracking_limit > 0.0)) {
    std::ostringstream what;
    what << "tracking limit must be a positive distance in m, not " << tracking_limit;
    throw InputError(what.str());
  }
  double lag = 0.0;
  for (const SectionSpec& s : arm.sections()) lag = std::max(lag, s.time_constant + s.dead_time);
  return lag > 0.0 ? 0.5 * tracking_limit / lag : std::numeric_limits<double>::infinity();
}

// Largest speed of a section tip per unit of progress along a -> b, in the follower's own
// measure (sectionTipDistance): the chords between 33 points, which the tips' smooth paths
// exceed by a fraction of a per cent.
double tipTravelRate(const Configuration& a, const Configuration& b) {
  constexpr int kSteps = 32;
  Configuration previous = a;
  double worst = 0.0;
  for (int k = 1; k <= kSteps; ++k) {
    Configuration next = interpolate(a, b, static_cast<double>(k) / kSteps);
    worst = std::max(worst, sectionTipDistance(previous, next));
    previous = std::move(next);
  }
  return worst * kSteps;
}
}  // namespace

TimeParameterizer::TimeParameterizer(const Arm& arm, double ramp_time, double tracking_limit)
    : TimeParameterizer(arm, limitsFromArm(arm, ramp_time), tracking_limit) {}

TimeParameterizer::TimeParameterizer(const Arm& arm, std::vector<SectionRateLimits> limits,
                                     double tracking_limit)
    : arm_(arm), limits_(std::move(limits)), tip_speed_(tipSpeedFor(arm, tracking_limit)) {
  if (static_cast<int>(limits_.size()) != arm_.sectionCount()) {
    throw InputError("rate limits: expected one entry per section");
  }
  for (const auto& l : limits_) {
    for (double v : {l.kappa_rate, l.length_rate, l.phi_rate, l.kappa_acceleration,
                     l.length_acceleration, l.phi_acceleration}) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw InputError("rate limits must be positive and finite");
    }
  }
}

TimeParameterizer::Profile TimeParameterizer::profile(const Configuration& a,
                                                      const Configuration& b) const {
  // In the normalised progress u, variable j moves |delta_j| u: its limits become
  // v_j / |delta_j| and a_j / |delta_j|; the tightest of them bounds u.
  double velocity = std::numeric_limits<double>::infinity();
  double acceleration = std::numeric_limits<double>::infinity();
  auto tighten = [&](double delta, double v, double acc) {
    const double d = std::abs(delta);
    if (d > 0.0) {
      velocity = std::min(velocity, v / d);
      acceleration = std::min(acceleration, acc / d);
    }
  };
  for (int i = 0; i < a.sections(); ++i) {
    const SectionRateLimits& l = limits_[static_cast<size_t>(i)];
    tighten(b.kappa[i] - a.kappa[i], l.kappa_rate, l.kappa_acceleration);
    tighten(b.length[i] - a.length[i], l.length_rate, l.length_acceleration);
    tighten(std::remainder(b.phi[i] - a.phi[i], 2.0 * M_PI), l.phi_rate, l.phi_acceleration);
  }
  if (!std::isfinite(velocity)) return {0.0, 0.0, 0.0};  // no motion
  if (std::isfinite(tip_speed_)) {
    const double travel = tipTravelRate(a, b);
    if (travel > 0.0) velocity = std::min(velocity, tip_speed_ / travel);
  }
  // Rest to rest over unit distance: a triangle if the rate limit is never reached.
  if (velocity * velocity / acceleration >= 1.0) {
    const double peak = std::sqrt(acceleration);
    return {peak, acceleration, 2.0 / peak};
  }
  return {velocity, acceleration, 1.0 / velocity + velocity / acceleration};
}

double TimeParameterizer::segmentDuration(const Configuration& a, const Configuration& b) const {
  return profile(a, b).duration;
}

Trajectory TimeParameterizer::parameterize(const std::vector<Configuration>& path,
                                           double period) const {
  if (path.empty()) throw InputError("trajectory: the path has no configurations");
  if (!(period > 0.0) || !std::isfinite(period)) {
    throw InputError("trajectory: the control period must be a positive number of seconds");
  }
  Trajectory out;
  out.period = period;
  out.waypoint_times.push_back(0.0);
  std::vector<Profile> profiles;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    profiles.push_back(profile(path[k], path[k + 1]));
    out.waypoint_times.push_back(out.waypoint_times.back() + profiles.back().duration);
  }
  const double total = out.waypoint_times.back();
  // A setpoint list this long is a unit mistake (rates of 1e-9, a period of 1e-9 s), not a
  // motion to send: refuse it rather than fill memory for hours.
  if (!(total / period <= static_cast<double>(kMaxSetpoints))) {
    // Name what sets the longest segment: the variable that moves farthest for its rate.
    size_t longest = 0;
    for (size_t k = 1; k < profiles.size(); ++k) {
      if (profiles[k].duration > profiles[longest].duration) longest = k;
    }
    const Configuration &a = path[longest], &b = path[longest + 1];
    double slowest = 0.0;
    std::ostringstream cause;
    for (int i = 0; i < a.sections(); ++i) {
      const SectionRateLimits& l = limits_[static_cast<size_t>(i)];
      const std::tuple<const char*, double, double> moves[3] = {
          {"kappa", b.kappa[i] - a.kappa[i], l.kappa_rate},
          {"length", b.length[i] - a.length[i], l.length_rate},
          {"phi", std::remainder(b.phi[i] - a.phi[i], 2.0 * M_PI), l.phi_rate}};
      for (const auto& [name, delta, rate] : moves) {
        if (std::abs(delta) / rate <= slowest) continue;
        slowest = std::abs(delta) / rate;
        cause.str("");
        cause << " (segment " << longest << ": " << name << "[" << i << "] moves by "
              << std::abs(delta) << " at a rate of " << rate << ")";
      }
    }
    std::ostringstream message;
    message << "trajectory: the path takes " << total << " s" << cause.str()
            << ", which at a period of " << period << " s is more than " << kMaxSetpoints
            << " setpoints (check the arm's rates and the period)";
    throw InputError(message.str());
  }
  const auto ticks = static_cast<size_t>(std::floor(total / period + 1e-9));
  size_t segment = 0;
  for (size_t tick = 0; tick <= ticks + 1; ++tick) {
    const double t = std::min(tick * period, total);
    while (segment + 1 < profiles.size() && t > out.waypoint_times[segment + 1]) ++segment;
    TrajectoryPoint point;
    point.time = t;
    if (profiles.empty()) {
      point.q = path.front();
      point.rate = Configuration(path.front().sections());
    } else {
      const Profile& p = profiles[segment];
      const double tau = t - out.waypoint_times[segment];
      const double ramp = p.velocity / std::max(p.acceleration, 1e-300);
      double u = 1.0, du = 0.0;
      if (p.duration > 0.0) {
        if (tau < ramp) {
          u = 0.5 * p.acceleration * tau * tau;
          du = p.acceleration * tau;
        } else if (tau < p.duration - ramp) {
          u = 0.5 * p.velocity * ramp + p.velocity * (tau - ramp);
          du = p.velocity;
        } else {
          const double left = std::max(p.duration - tau, 0.0);
          u = 1.0 - 0.5 * p.acceleration * left * left;
          du = p.acceleration * left;
        }
      }
      u = std::clamp(u, 0.0, 1.0);
      const Configuration& a = path[segment];
      const Configuration& b = path[segment + 1];
      point.q = interpolate(a, b, u);
      point.rate = Configuration(a.sections());
      point.rate.kappa = du * (b.kappa - a.kappa);
      point.rate.length = du * (b.length - a.length);
      for (int i = 0; i < a.sections(); ++i) {
        point.rate.phi[i] = du * std::remainder(b.phi[i] - a.phi[i], 2.0 * M_PI);
      }
    }
    out.points.push_back(point);
    if (t >= total) break;
  }
  return out;
}

}  // namespace cgrasp
