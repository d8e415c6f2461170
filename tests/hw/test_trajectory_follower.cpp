// The follower's host watchdog (§8) against a simulated arm in simulated time: every
// abort cause, the STOPs, and a clean run's numbers.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>

#include "cgrasp/hw/SimulatedArm.h"
#include "cgrasp/hw/TimeParameterization.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
/// A simulated arm that records every command and can misbehave on cue.
class TestArm : public SimulatedArm {
 public:
  using SimulatedArm::SimulatedArm;
  std::vector<ArmCommand> sent;
  int reads = 0;
  int silent_after = -1;     ///< reads after which no STATE comes
  uint32_t ack_cap = ~0u;    ///< never acknowledge a seq above this
  bool fail_writes = false;  ///< write() errors

 protected:
  HardwareStatus doRead(double time, double period, std::vector<ArmState>& out) override {
    ++reads;
    const size_t before = out.size();
    HardwareStatus s = SimulatedArm::doRead(time, period, out);
    if (silent_after >= 0 && reads > silent_after) out.resize(before);
    for (auto& st : out) st.seq = std::min(st.seq, ack_cap);
    return s;
  }
  HardwareStatus doWrite(const ArmCommand& c, double time, double period) override {
    sent.push_back(c);
    if (fail_writes && c.kind == ArmCommand::Kind::kSetpoint)
      return HardwareStatus::error("cable unplugged");
    return SimulatedArm::doWrite(c, time, period);
  }
};

/// A clock that runs a callback when simulated time passes a mark.
class CueClock : public SimulatedClock {
 public:
  double cue_at = 1e300;
  std::function<void()> cue;
  void sleepUntil(double t) override {
    SimulatedClock::sleepUntil(t);
    if (t >= cue_at && cue) {
      cue();
      cue = nullptr;
    }
  }
};

const Arm& octarm() {
  static const Arm arm = loadArm("octarm");
  return arm;
}

std::vector<Configuration> samplePath() {
  const Configuration a{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  const Configuration b{{0.5, 3.6, 2.0}, {0.32, 0.31, 0.42}};
  const Configuration c{{0.8, 3.7, 4.0}, {0.33, 0.33, 0.44}};
  return {a, b, c};
}

Trajectory sampleTrajectory() {
  return TimeParameterizer(octarm()).parameterize(samplePath(), 0.01);
}

size_t count(const std::vector<ArmCommand>& sent, ArmCommand::Kind kind) {
  size_t n = 0;
  for (const auto& c : sent) n += c.kind == kind;
  return n;
}
}  // namespace

TEST_CASE("a clean run streams the whole trajectory and ends with STOP at the goal") {
  const Trajectory traj = sampleTrajectory();
  TestArm arm(octarm(), traj.points.front().q);
  SimulatedClock clock;
  const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
  INFO(r.message);
  REQUIRE(r.reached());
  // STOP first, then every setpoint of the trajectory in order, on time, then STOP.
  REQUIRE(arm.sent.size() >= traj.points.size() + 2);
  CHECK(arm.sent.front().kind == ArmCommand::Kind::kStop);
  CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  for (size_t k = 0; k < traj.points.size(); ++k) {
    const ArmCommand& c = arm.sent[k + 1];
    REQUIRE(c.kind == ArmCommand::Kind::kSetpoint);
    CHECK(c.seq == arm.sent[k].seq + 1);
    CHECK(c.time == traj.points[k].time);
    CHECK((c.q.kappa - traj.points[k].q.kappa).norm() == 0.0);
  }
  // After the trajectory: the final waypoint again, at later times, until it is reached.
  for (size_t k = traj.points.size() + 1; k + 1 < arm.sent.size(); ++k) {
    CHECK(arm.sent[k].time > arm.sent[k - 1].time);
    CHECK((arm.sent[k].q.kappa - traj.points.back().q.kappa).norm() == 0.0);
  }
  CHECK(r.setpoints == count(arm.sent, ArmCommand::Kind::kSetpoint));
  CHECK(arm.controller().counters().accepted == r.setpoints);
  CHECK(arm.controller().counters().rejected == 0);
  CHECK(sectionTipDistance(r.final_state, traj.points.back().q) <= 0.05);
  CHECK(r.max_tracking_error > 0.0);  // a lagging arm is never exactly on the setpoint
  CHECK(r.max_tracking_error < 0.05);
  CHECK(r.rms_tracking_error <= r.max_tracking_error);
  CHECK(r.late_ticks == 0);
  CHECK(r.skipped_ticks == 0);
  CHECK(r.lateness.size() >= traj.points.size());
  CHECK(arm.lifecycleState() == LifecycleState::kInactive);
}

TEST_CASE("an arm away from the path's start gets no setpoint") {
  const Trajectory traj = sampleTrajectory();
  Configuration elsewhere = traj.points.front().q;
  elsewhere.kappa[2] = 2.0;  // the tip is centimetres away
  TestArm arm(octarm(), elsewhere);
  SimulatedClock clock;
  const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
  CHECK(r.outcome == FollowOutcome::kAwayFromStart);
  CHECK(count(arm.sent, ArmCommand::Kind::kSetpoint) == 0);
  CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  CHECK(r.message.find("start") != std::string::npos);
}

TEST_CASE("every host watchdog cause aborts the run with STOP") {
  const Trajectory traj = sampleTrajectory();
  const Configuration start = traj.points.front().q;
  SimulatedClock clock;
  SECTION("silence") {
    TestArm arm(octarm(), start);
    arm.silent_after = 50;
    const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
    CHECK(r.outcome == FollowOutcome::kSilence);
    // Aborted 100 ms after the last STATE, to within a tick.
    CHECK(count(arm.sent, ArmCommand::Kind::kSetpoint) <= 50 + 15);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  }
  SECTION("a stuck arm: tracking error above the limit for 0.5 s") {
    TestArm arm(octarm(), start);
    arm.controller().dynamics().setStuck(true);
    const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
    CHECK(r.outcome == FollowOutcome::kTrackingError);
    CHECK(r.max_tracking_error > 0.05);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  }
  SECTION("REJECTED: the trajectory is faster than the arm allows") {
    Arm slow = octarm();
    std::vector<SectionSpec> specs = slow.sections();
    for (auto& s : specs) s.kappa_rate *= 0.5;
    TestArm arm(Arm("slow", specs), start);
    const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
    CHECK(r.outcome == FollowOutcome::kRejected);
    CHECK(arm.controller().counters().rejected >= 1);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  }
  SECTION("FAULT") {
    TestArm arm(octarm(), start);
    CueClock cue;
    cue.cue_at = 0.5;
    cue.cue = [&] { arm.controller().gate().setFault(true); };
    const FollowReport r = TrajectoryFollower(arm, cue).follow(traj);
    CHECK(r.outcome == FollowOutcome::kFault);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
  }
  SECTION("the final waypoint never acknowledged: not reached within 5 s") {
    TestArm arm(octarm(), start);
    // seq 1 is the first STOP, the trajectory's setpoints 2 .. n + 1: its last one is
    // never acknowledged, though the arm tracks everything before it.
    arm.ack_cap = static_cast<uint32_t>(traj.points.size());
    const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
    CHECK(r.outcome == FollowOutcome::kNotReached);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
    CHECK(arm.sent[arm.sent.size() - 2].time >= traj.duration() + 5.0 - 0.02);
  }
  SECTION("a stop request (SIGINT) from outside") {
    TestArm arm(octarm(), start);
    CueClock cue;
    cue.cue_at = 1.0;
    TrajectoryFollower follower(arm, cue);
    cue.cue = [&] { follower.requestStop(); };
    const FollowReport r = follower.follow(traj);
    CHECK(r.outcome == FollowOutcome::kInterrupted);
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
    CHECK(arm.sent[arm.sent.size() - 2].time == Approx(1.0).margin(0.011));
  }
  SECTION("a hardware error") {
    TestArm arm(octarm(), start);
    arm.fail_writes = true;
    const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
    CHECK(r.outcome == FollowOutcome::kHardwareError);
    CHECK(r.message == "cable unplugged");
    CHECK(arm.sent.back().kind == ArmCommand::Kind::kStop);
    CHECK(arm.lifecycleState() == LifecycleState::kError);
  }
}

TEST_CASE("late ticks are counted and missed ones skipped, never sent slower than planned") {
  const Trajectory traj = sampleTrajectory();
  TestArm arm(octarm(), traj.points.front().q);
  // A clock that oversleeps by 35 ms once a second.
  class LateClock : public SimulatedClock {
   public:
    void sleepUntil(double t) override {
      const double extra = std::fmod(t, 1.0) < 0.0099 && t > 0.5 ? 0.035 : 0.0;
      SimulatedClock::sleepUntil(t + extra);
    }
  } clock;
  const FollowReport r = TrajectoryFollower(arm, clock).follow(traj);
  REQUIRE(r.reached());
  CHECK(r.late_ticks >= static_cast<size_t>(traj.duration()) - 1);
  CHECK(r.skipped_ticks >= 2 * r.late_ticks - 2);
  CHECK(arm.controller().counters().rejected == 0);
  // Every setpoint sent is one of the trajectory's (or the final waypoint held).
  for (const auto& c : arm.sent) {
    if (c.kind != ArmCommand::Kind::kSetpoint || c.time > traj.duration()) continue;
    const auto k = static_cast<size_t>(std::lround(c.time / traj.period));
    CHECK((c.q.kappa - traj.points[std::min(k, traj.points.size() - 1)].q.kappa).norm() < 1e-12);
  }
}

TEST_CASE("the follower runs in its own thread and reports through wait()") {
  const Trajectory traj = sampleTrajectory();
  TestArm arm(octarm(), traj.points.front().q);
  SimulatedClock clock;
  TrajectoryFollower follower(arm, clock);
  follower.start(traj);
  const FollowReport r = follower.wait();
  CHECK(r.reached());
  CHECK_THROWS(follower.wait());
}

TEST_CASE("tip distance is zero for equal configurations and grows with the tip's motion") {
  const Configuration a{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  Configuration b = a;
  CHECK(sectionTipDistance(a, b) == 0.0);
  b.length[2] += 0.01;  // a straight distal section: its tip moves 1 cm along itself
  CHECK(sectionTipDistance(a, b) == Approx(0.01));
}

TEST_CASE("follower: a monitor halts the run; the arm, held there, follows a second run") {
  Configuration a(3), b(3);
  a.kappa << -1.8, 3.3, -4.0;
  a.length << 0.30, 0.28, 0.35;
  b.kappa << -1.8, 3.3, 2.7;
  b.length << 0.30, 0.28, 0.325;
  SimulatedArm arm(octarm(), a);
  SimulatedClock clock;
  const TimeParameterizer timing(octarm(), 0.5);
  const Trajectory first = timing.parameterize({a, b}, 0.01);
  FollowerOptions options;
  int asked = 0;
  options.monitor = [&](double t, const Configuration&, const Configuration& measured) {
    ++asked;
    CHECK(measured.sections() == 3);
    return t < 1.25;
  };
  const FollowReport halted = TrajectoryFollower(arm, clock, options).follow(first);
  REQUIRE(halted.outcome == FollowOutcome::kHalted);
  CHECK(halted.halted_at == Approx(1.25).margin(0.011));
  // Every setpoint before the halt was sent, none after it.
  CHECK(static_cast<int>(halted.setpoints) == asked - 1);
  CHECK(halted.last_setpoint.kappa[2] < -3.0);  // still early in the distal curl
  // STOP holds the arm where it is: a second later it has not moved on.
  clock.sleepUntil(clock.now() + 1.0);
  arm.read(clock.now(), 0.01);
  const Configuration held = arm.latestState()->q;
  CHECK(sectionTipDistance(held, halted.final_state) < 1e-3);
  // A new run from there, on the same arm and clock, is followed to its end.
  const FollowReport second =
      TrajectoryFollower(arm, clock).follow(timing.parameterize({held, b}, 0.01));
  INFO(second.message);
  REQUIRE(second.reached());
  CHECK(second.max_tracking_error < 0.03);
}
