#include "cgrasp/hw/TrajectoryFollower.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <thread>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/SpatialKinematics.h"

namespace cgrasp {

const char* toString(FollowOutcome outcome) {
  switch (outcome) {
    case FollowOutcome::kReached:
      return "reached";
    case FollowOutcome::kAwayFromStart:
      return "away_from_start";
    case FollowOutcome::kSilence:
      return "silence";
    case FollowOutcome::kRejected:
      return "rejected";
    case FollowOutcome::kFault:
      return "fault";
    case FollowOutcome::kTrackingError:
      return "tracking_error";
    case FollowOutcome::kNotReached:
      return "not_reached";
    case FollowOutcome::kHalted:
      return "halted";
    case FollowOutcome::kInterrupted:
      return "interrupted";
    case FollowOutcome::kHardwareError:
      return "hardware_error";
  }
  return "unknown";
}

double SteadyClock::now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void SteadyClock::sleepUntil(double time) {
  using namespace std::chrono;
  std::this_thread::sleep_until(
      steady_clock::time_point(duration_cast<steady_clock::duration>(duration<double>(time))));
}

double FollowReport::latenessQuantile(double q) const {
  if (lateness.empty()) return 0.0;
  std::vector<double> sorted = lateness;
  const auto k =
      static_cast<size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(sorted.size() - 1) + 0.5);
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(k), sorted.end());
  return sorted[k];
}

double sectionTipDistance(const Configuration& a, const Configuration& b) {
  const auto ta = spatialTips(a);
  const auto tb = spatialTips(b);
  double worst = 0.0;
  for (size_t i = 1; i < ta.size() && i < tb.size(); ++i)
    worst = std::max(worst, (ta[i].translation() - tb[i].translation()).norm());
  return worst;
}

/// One execution of one trajectory: the state of the watchdog between ticks.
class TrajectoryFollower::Run {
 public:
  Run(TrajectoryFollower& f, const Trajectory& t)
      : f_(f), arm_(f.arm_), o_(f.options_), traj_(t), origin_(f.clock_.now()) {}

  FollowReport execute() {
    report_.duration = traj_.duration();
    const Configuration& start = traj_.points.front().q;
    report_.last_setpoint = start;
    if (!bringUp()) return report_;
    // 1. STOP, then where is the arm?
    if (!sendStop()) return report_;
    const double asked = now();
    while (!arm_.latestState()) {
      if (!read(false)) return report_;
      if (arm_.latestState()) break;
      if (now() - asked > o_.connect_timeout) {
        return abort(
            FollowOutcome::kSilence,
            "no STATE from the arm within " + number(o_.connect_timeout) + " s of the first STOP");
      }
      f_.clock_.sleepUntil(f_.clock_.now() + traj_.period);
    }
    const ArmState first = *arm_.latestState();
    if (first.flags & wire::kFault) return abort(FollowOutcome::kFault, "the arm reports FAULT");
    const double away = sectionTipDistance(first.q, start);
    if (away > o_.tracking_limit) {
      return abort(FollowOutcome::kAwayFromStart,
                   "the arm is " + number(away) + " m from the path's start (limit " +
                       number(o_.tracking_limit) + " m); nothing was sent");
    }
    // 2. Stream.
    streaming_ = true;
    const double begin = now();
    begin_ = begin;
    last_state_ = begin;
    const size_t n = traj_.points.size();
    const double period = traj_.period;
    size_t k = 0;
    for (;;) {
      double due_time =
          k < n ? traj_.points[k].time : report_.duration + static_cast<double>(k - n + 1) * period;
      f_.clock_.sleepUntil(origin_ + begin + due_time);
      const double t = now();
      const double late = std::max(0.0, t - (begin + due_time));
      report_.lateness.push_back(late);
      if (late > 0.5 * period) ++report_.late_ticks;
      // Ticks a whole period behind are dropped, not sent late.
      while (k + 1 < n && t - (begin + traj_.points[k + 1].time) >= 0.0 &&
             t - (begin + due_time) >= period) {
        ++k;
        ++report_.skipped_ticks;
        due_time = traj_.points[k].time;
      }
      if (!read(true)) return report_;
      if (finished_) return finish(begin);
      if (f_.stop_requested_.load())
        return abort(FollowOutcome::kInterrupted, "stopped on request (signal)");
      if (t - last_state_ > o_.silence_timeout) {
        return abort(FollowOutcome::kSilence, "no valid STATE for " + number(t - last_state_) +
                                                  " s (limit " + number(o_.silence_timeout) +
                                                  " s)");
      }
      if (k >= n && t - (begin + report_.duration) > o_.settle_timeout) {
        return abort(FollowOutcome::kNotReached,
                     "the arm did not reach the final waypoint within " +
                         number(o_.settle_timeout) + " s of the last setpoint (" +
                         number(sectionTipDistance(arm_.latestState()->q, traj_.points.back().q)) +
                         " m away)");
      }
      const Configuration& setpoint = k < n ? traj_.points[k].q : traj_.points.back().q;
      if (o_.monitor && k < n &&
          !o_.monitor(traj_.points[k].time, setpoint, arm_.latestState()->q)) {
        report_.halted_at = traj_.points[k].time;
        return abort(FollowOutcome::kHalted,
                     "halted by the monitor at t = " + number(traj_.points[k].time) + " s");
      }
      ArmCommand& c = arm_.command();
      c.kind = ArmCommand::Kind::kSetpoint;
      c.seq = ++seq_;
      c.time = due_time;
      c.q = setpoint;
      report_.last_setpoint = setpoint;
      if (first_setpoint_seq_ == 0) first_setpoint_seq_ = c.seq;
      sent_.push_back(c.q);
      if (k + 1 == n) final_seq_ = c.seq;
      if (!write()) return report_;
      ++report_.setpoints;
      ++k;
    }
  }

 private:
  static std::string number(double v) {
    std::ostringstream os;
    os.precision(3);
    os << v;
    return os.str();
  }
  double now() const { return f_.clock_.now() - origin_; }

  bool bringUp() {
    if (arm_.lifecycleState() == LifecycleState::kUnconfigured ||
        arm_.lifecycleState() == LifecycleState::kError) {
      const HardwareStatus s = arm_.configure();
      if (!s.isOk()) {
        hardwareError(s);
        return false;
      }
    }
    if (arm_.lifecycleState() == LifecycleState::kInactive) {
      const HardwareStatus s = arm_.activate();
      if (!s.isOk()) {
        hardwareError(s);
        return false;
      }
    }
    return true;
  }

  void hardwareError(const HardwareStatus& s) {
    report_.outcome = FollowOutcome::kHardwareError;
    report_.message = s.reason();
  }

  bool write() {
    const HardwareStatus s = arm_.write(f_.clock_.now(), traj_.period);
    if (!s.isOk()) {
      abort(FollowOutcome::kHardwareError, s.reason());
      return false;
    }
    return true;
  }

  bool sendStop() {
    ArmCommand& c = arm_.command();
    c.kind = ArmCommand::Kind::kStop;
    c.seq = ++seq_;
    c.time = now();
    return write();
  }

  /// Reads and examines every new STATE; false when the run has ended.
  bool read(bool watch) {
    // The arm gets the clock's own time: it may outlive this run (a halt, then another
    // trajectory), and a simulated arm's time must never run backwards.
    const HardwareStatus s = arm_.read(f_.clock_.now(), traj_.period);
    if (!s.isOk()) {
      abort(FollowOutcome::kHardwareError, s.reason());
      return false;
    }
    for (const ArmState& st : arm_.states()) {
      if (watch && !examine(st)) return false;
    }
    return true;
  }

  bool examine(const ArmState& st) {
    ++report_.states;
    const double received = st.received - origin_;  // on this run's time
    last_state_ = received;
    report_.final_state = st.q;
    if (st.flags & wire::kFault) {
      abort(FollowOutcome::kFault, "the arm reports FAULT");
      return false;
    }
    if (st.flags & wire::kRejected) {
      abort(FollowOutcome::kRejected,
            "the arm rejected a setpoint (STATE seq " + std::to_string(st.seq) + ")");
      return false;
    }
    const bool ours = first_setpoint_seq_ != 0 && st.seq >= first_setpoint_seq_ &&
                      st.seq - first_setpoint_seq_ < sent_.size();
    const Configuration& commanded =
        ours ? sent_[st.seq - first_setpoint_seq_] : traj_.points.front().q;
    const double error = sectionTipDistance(commanded, st.q);
    report_.max_tracking_error = std::max(report_.max_tracking_error, error);
    sum_squares_ += error * error;
    ++tracked_;
    report_.rms_tracking_error = std::sqrt(sum_squares_ / static_cast<double>(tracked_));
    if (o_.record) report_.recording.push_back({received, commanded, st.q, error});
    if (error > o_.tracking_limit) {
      if (above_since_ < 0.0) above_since_ = received;
      if (received - above_since_ >= o_.tracking_duration) {
        abort(FollowOutcome::kTrackingError,
              "tracking error " + number(error) + " m above the limit " +
                  number(o_.tracking_limit) + " m for " + number(received - above_since_) + " s");
        return false;
      }
    } else {
      above_since_ = -1.0;
    }
    if (final_seq_ != 0 && st.seq >= final_seq_ && ours &&
        sectionTipDistance(traj_.points.back().q, st.q) <= o_.tracking_limit) {
      finished_ = true;
    }
    return true;
  }

  FollowReport finish(double begin) {
    report_.outcome = FollowOutcome::kReached;
    report_.elapsed = now() - begin;
    sendStop();
    if (arm_.lifecycleState() == LifecycleState::kActive) arm_.deactivate();
    return report_;
  }

  FollowReport abort(FollowOutcome outcome, const std::string& message) {
    if (aborted_) return report_;
    aborted_ = true;
    report_.outcome = outcome;
    report_.message = message;
    if (streaming_) report_.elapsed = now() - begin_;
    ArmCommand& c = arm_.command();
    c.kind = ArmCommand::Kind::kStop;
    c.seq = ++seq_;
    c.time = now();
    arm_.write(f_.clock_.now(), traj_.period);  // best effort: the arm may be why we abort
    if (arm_.lifecycleState() == LifecycleState::kActive) arm_.deactivate();
    return report_;
  }

  TrajectoryFollower& f_;
  ArmInterface& arm_;
  const FollowerOptions& o_;
  const Trajectory& traj_;
  double origin_;
  FollowReport report_;
  uint32_t seq_ = 0;
  uint32_t first_setpoint_seq_ = 0;
  uint32_t final_seq_ = 0;
  std::vector<Configuration> sent_;
  double last_state_ = 0.0;
  double above_since_ = -1.0;
  double sum_squares_ = 0.0;
  size_t tracked_ = 0;
  double begin_ = 0.0;
  bool streaming_ = false;
  bool finished_ = false;
  bool aborted_ = false;
};

TrajectoryFollower::TrajectoryFollower(ArmInterface& arm, FollowerClock& clock,
                                       FollowerOptions options)
    : arm_(arm), clock_(clock), options_(options) {
  for (double v : {options_.tracking_limit, options_.tracking_duration, options_.silence_timeout,
                   options_.connect_timeout, options_.settle_timeout}) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw InputError("follower: limits and timeouts must be positive finite numbers");
  }
}

TrajectoryFollower::~TrajectoryFollower() {
  if (running_.valid()) {
    requestStop();
    running_.wait();
  }
}

FollowReport TrajectoryFollower::follow(const Trajectory& trajectory) {
  if (trajectory.points.empty()) throw InputError("follower: the trajectory has no setpoints");
  if (!(trajectory.period > 0.0) || !std::isfinite(trajectory.period))
    throw InputError("follower: the trajectory's period must be positive");
  stop_requested_.store(false);
  Run run(*this, trajectory);
  return run.execute();
}

void TrajectoryFollower::start(const Trajectory& trajectory) {
  if (running_.valid()) throw std::logic_error("follower: a run is already in progress");
  if (trajectory.points.empty()) throw InputError("follower: the trajectory has no setpoints");
  stop_requested_.store(false);
  running_ = std::async(std::launch::async, [this, trajectory]() {
    Run run(*this, trajectory);
    return run.execute();
  });
}

bool TrajectoryFollower::waitFor(double seconds) {
  if (!running_.valid()) return true;
  return running_.wait_for(std::chrono::duration<double>(seconds)) == std::future_status::ready;
}

FollowReport TrajectoryFollower::wait() {
  if (!running_.valid()) throw std::logic_error("follower: no run in progress");
  return running_.get();
}

}  // namespace cgrasp
