/// \file TrajectoryFollower.h
/// Streams a timed trajectory to any ArmInterface at the control period and watches the
/// feedback as CONVENTIONS.md §8's host watchdog says:
///
/// 1. STOP, then read the measured state; if the arm is not within the tracking limit of
///    the path's start, abort before any setpoint is sent.
/// 2. One setpoint per tick, paced by the clock (steady clock in real time, or simulated
///    time), from the path's start to its final waypoint; then the final waypoint again
///    at later times until the arm has accepted it and is within the tracking limit.
/// 3. Abort on: no valid STATE for `silence_timeout`; REJECTED or FAULT; tracking error
///    (largest distance between commanded and measured section tips) above the limit for
///    `tracking_duration`; the final waypoint not reached `settle_timeout` after the last
///    setpoint; requestStop(); a hardware error. Every abort, and the end, sends STOP.
/// 4. Halt when the `monitor` says so (replanning from new camera frames): STOP, so the
///    arm holds where it is (§8), and the report says when.
///
/// Every STATE is examined, not only the newest. A tick more than one period behind is
/// not made up: the follower jumps to the setpoint due now, so the arm never sees the
/// trajectory run slower than planned.
#pragma once

#include <atomic>
#include <functional>
#include <future>
#include <string>
#include <vector>

#include "cgrasp/hw/ArmInterface.h"
#include "cgrasp/hw/TimeParameterization.h"

namespace cgrasp {

/// The follower's time source: seconds on some monotonic clock.
class FollowerClock {
 public:
  virtual ~FollowerClock() = default;
  virtual double now() = 0;
  /// Returns at or after `time` (at once if it has passed).
  virtual void sleepUntil(double time) = 0;
};

/// Real time: std::chrono::steady_clock and sleep_until.
class SteadyClock : public FollowerClock {
 public:
  double now() override;
  void sleepUntil(double time) override;
};

/// Simulated time: sleepUntil jumps there at once. For SimulatedArm or a physics arm,
/// whose state advances with the time read() is given.
class SimulatedClock : public FollowerClock {
 public:
  double now() override { return time_; }
  void sleepUntil(double time) override {
    if (time > time_) time_ = time;
  }

 private:
  double time_ = 0.0;
};

/// Asked before every setpoint with its trajectory time (s), its configuration and the
/// latest measured state: true sends it, false halts the run there (STOP: the arm holds
/// where it is). It runs in the follower's thread between ticks, so in real time it
/// must take well under a control period.
using FollowMonitor =
    std::function<bool(double time, const Configuration& setpoint, const Configuration& measured)>;

/// The host watchdog's limits; the defaults are §8's.
struct FollowerOptions {
  double tracking_limit = kDefaultTrackingLimit;  ///< m between commanded and measured section tips
  double tracking_duration = 0.5;                 ///< s above the limit before an abort
  double silence_timeout = 0.1;                   ///< s without a valid STATE
  double connect_timeout = 1.0;  ///< s to wait for the first STATE after the first STOP
  double settle_timeout = 5.0;   ///< s after the last setpoint to reach the final waypoint
  bool record = false;           ///< keep every measured state in the report
  FollowMonitor monitor;         ///< empty: never halt
};

/// Why a run ended.
enum class FollowOutcome {
  kReached,        ///< the arm reached the final waypoint
  kAwayFromStart,  ///< the arm was not at the path's start: nothing was sent
  kSilence,        ///< no valid STATE in time
  kRejected,       ///< the controller refused a setpoint
  kFault,          ///< the controller reported FAULT
  kTrackingError,  ///< tracking error above the limit for too long
  kNotReached,     ///< the final waypoint was not reached in time
  kInterrupted,    ///< requestStop() (SIGINT, SIGTERM)
  kHalted,         ///< the monitor halted the run (FollowerOptions::monitor)
  kHardwareError,  ///< a read or write failed
};

/// Short name of an outcome: "reached", "silence", "rejected", ...
const char* toString(FollowOutcome outcome);

/// One measured state with the setpoint it was compared against.
struct TrackedState {
  double time;  ///< s since the run began (its first STOP)
  Configuration commanded, measured;
  double error;  ///< m, largest section-tip distance
};

/// What happened during a run.
struct FollowReport {
  FollowOutcome outcome = FollowOutcome::kReached;
  std::string message;              ///< one line: the cause of an abort, with its numbers
  size_t setpoints = 0;             ///< SETPOINTs sent
  size_t late_ticks = 0;            ///< ticks sent more than half a period after they were due
  size_t skipped_ticks = 0;         ///< ticks dropped because a whole period had passed
  std::vector<double> lateness;     ///< s after its due time that each tick was sent
  size_t states = 0;                ///< STATEs examined
  double max_tracking_error = 0.0;  ///< m
  double rms_tracking_error = 0.0;  ///< m
  double duration = 0.0;            ///< the trajectory's duration, s
  double elapsed = 0.0;             ///< from the first setpoint to the final STOP, s
  Configuration final_state;        ///< the last measured state
  /// The last setpoint sent (the path's start when none was).
  Configuration last_setpoint;
  double halted_at = 0.0;               ///< trajectory time of the setpoint the monitor refused, s
  std::vector<TrackedState> recording;  ///< with FollowerOptions::record
  bool reached() const { return outcome == FollowOutcome::kReached; }
  /// The q-quantile (0 median, 1 max: q in [0, 1]) of the ticks' lateness, s; 0 if none.
  double latenessQuantile(double q) const;
};

/// Largest distance (m) between corresponding section tips of two configurations.
double sectionTipDistance(const Configuration& a, const Configuration& b);

class TrajectoryFollower {
 public:
  /// The arm must outlive the follower; it is configured and activated if it is not.
  TrajectoryFollower(ArmInterface& arm, FollowerClock& clock, FollowerOptions options = {});
  ~TrajectoryFollower();

  /// Runs the trajectory to its end or an abort, in the calling thread.
  FollowReport follow(const Trajectory& trajectory);
  /// Runs it in the follower's own thread; collect the report with wait().
  void start(const Trajectory& trajectory);
  FollowReport wait();
  /// True once the run started by start() has ended, waiting at most `seconds`.
  bool waitFor(double seconds);
  /// Thread-safe: abort the run as soon as the current tick ends (STOP is sent).
  void requestStop() { stop_requested_.store(true); }

 private:
  class Run;
  ArmInterface& arm_;
  FollowerClock& clock_;
  FollowerOptions options_;
  std::atomic<bool> stop_requested_{false};
  std::future<FollowReport> running_;
};

}  // namespace cgrasp
