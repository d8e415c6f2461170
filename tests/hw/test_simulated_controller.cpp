// The controller's rules (§8) and the simulated actuators, against the rules' own numbers
// and the analytic first-order and rate-limited responses.
#include <catch2/catch.hpp>
#include <cmath>

#include "cgrasp/hw/ArmDynamics.h"
#include "cgrasp/hw/SetpointGate.h"
#include "cgrasp/hw/SimulatedController.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
// One section with round numbers: kappa in [-5, 5] at 1 /(m s), length [0.2, 0.6] at 0.1 m/s.
Arm oneSection(const std::string& extra = "", double kappa_rate = 1.0) {
  return parseArm(
      "sections:\n  - {kappa: [-5, 5], length: [0.2, 0.6], radius: 0.02, "
      "kappa_rate: " +
          std::to_string(kappa_rate) + ", length_rate: 0.1" + extra + "}\n",
      "one.yaml");
}

wire::Message setpoint(uint32_t seq, double time, double kappa, double length) {
  wire::Message m;
  m.type = wire::MessageType::kSetpoint;
  m.seq = seq;
  m.time = time;
  m.q = Configuration({kappa}, {length});
  return m;
}

const Configuration kRest({0.0}, {0.4});
}  // namespace

TEST_CASE("the first setpoint of a session may be as far as the rates cover in 2 s") {
  const Arm arm = oneSection();
  SetpointGate gate(arm);
  // 2 s of kappa_rate 1 is 2 /m, with the 5 % slack 2.1 /m.
  CHECK(gate.onSetpoint(setpoint(7, 0.0, 2.2, 0.4), kRest, 0.0) == SetpointVerdict::kRejected);
  CHECK((gate.takeFlags() & wire::kRejected) != 0);
  CHECK((gate.takeFlags() & wire::kRejected) == 0);  // one STATE carries it
  CHECK(gate.onSetpoint(setpoint(7, 0.0, 2.0, 0.4), kRest, 0.0) == SetpointVerdict::kAccepted);
  CHECK(gate.lastAcceptedSeq() == 7);
  CHECK((gate.takeFlags() & wire::kActive) != 0);
}

TEST_CASE("within a session, rates hold with 5 % slack over the trajectory time") {
  const Arm arm = oneSection();
  SetpointGate gate(arm);
  REQUIRE(gate.onSetpoint(setpoint(1, 0.0, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kAccepted);
  // 0.1 s of trajectory time: kappa may move 0.1 * 1.05.
  CHECK(gate.onSetpoint(setpoint(2, 0.1, 0.104, 0.4), kRest, 0.01) == SetpointVerdict::kAccepted);
  CHECK(gate.onSetpoint(setpoint(3, 0.2, 0.104 + 0.106, 0.4), kRest, 0.02) ==
        SetpointVerdict::kRejected);
  CHECK(gate.onSetpoint(setpoint(4, 0.2, 0.104, 0.4 + 0.0104), kRest, 0.03) ==
        SetpointVerdict::kAccepted);
  CHECK(gate.onSetpoint(setpoint(5, 0.3, 0.104, 0.4104 + 0.0106), kRest, 0.04) ==
        SetpointVerdict::kRejected);
  // The refusals changed nothing: the last accepted is still seq 4.
  CHECK(gate.lastAcceptedSeq() == 4);
  CHECK(gate.target().length[0] == Approx(0.4104));
}

TEST_CASE("late and repeated seq are ignored without REJECTED; bad values are rejected") {
  const Arm arm = oneSection();
  SetpointGate gate(arm);
  REQUIRE(gate.onSetpoint(setpoint(10, 0.0, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kAccepted);
  gate.takeFlags();
  CHECK(gate.onSetpoint(setpoint(10, 0.01, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kIgnored);
  CHECK(gate.onSetpoint(setpoint(9, 0.01, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kIgnored);
  CHECK((gate.takeFlags() & wire::kRejected) == 0);
  CHECK(gate.onSetpoint(setpoint(11, 0.01, NAN, 0.4), kRest, 0.0) == SetpointVerdict::kRejected);
  CHECK(gate.onSetpoint(setpoint(12, 10.0, 5.5, 0.4), kRest, 0.0) == SetpointVerdict::kRejected);
  CHECK(gate.onSetpoint(setpoint(13, 10.0, 0.0, 0.19), kRest, 0.0) == SetpointVerdict::kRejected);
  // An accepted setpoint in between does not clear the REJECTED of the next STATE.
  CHECK(gate.onSetpoint(setpoint(14, 0.02, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kAccepted);
  CHECK((gate.takeFlags() & wire::kRejected) != 0);
  wire::Message phi = setpoint(15, 0.03, 0.0, 0.4);
  phi.q.phi[0] = 0.1;  // a planar arm has no twist
  CHECK(gate.onSetpoint(phi, kRest, 0.0) == SetpointVerdict::kRejected);
}

TEST_CASE("a STOP ends the session: the next setpoint starts one, whatever its seq") {
  const Arm arm = oneSection();
  SetpointGate gate(arm);
  REQUIRE(gate.onSetpoint(setpoint(100, 5.0, 0.0, 0.4), kRest, 0.0) == SetpointVerdict::kAccepted);
  gate.onStop();
  CHECK_FALSE(gate.active());
  CHECK((gate.takeFlags() & wire::kHolding) != 0);
  // Lower seq and an earlier time: a new session, judged against the measured state.
  CHECK(gate.onSetpoint(setpoint(1, 0.0, 1.5, 0.4), kRest, 1.0) == SetpointVerdict::kAccepted);
  CHECK(gate.active());
}

TEST_CASE("the controller's watchdog holds after 100 ms without an accepted setpoint") {
  const Arm arm = oneSection();
  SimulatedController c(arm, kRest);
  REQUIRE(c.receive(setpoint(1, 0.0, 0.5, 0.4), 0.0) == SetpointVerdict::kAccepted);
  CHECK((c.tick(0.05).flags & wire::kActive) != 0);
  CHECK((c.tick(0.099).flags & wire::kActive) != 0);
  const wire::Message held = c.tick(0.101);
  CHECK((held.flags & wire::kHolding) != 0);
  CHECK((held.flags & wire::kActive) == 0);
  CHECK(c.counters().watchdog_holds == 1);
  // Holding means staying put, not going on towards the old target.
  const double there = c.measured().kappa[0];
  c.tick(2.0);
  CHECK(c.measured().kappa[0] == Approx(there).margin(1e-12));
  // The next setpoint must again be within 2 s of rate of the measured state, and its seq
  // above the last accepted (the session goes on).
  CHECK(c.receive(setpoint(1, 0.2, there, 0.4), 2.0) == SetpointVerdict::kIgnored);
  CHECK(c.receive(setpoint(2, 0.2, there + 2.2, 0.4), 2.0) == SetpointVerdict::kRejected);
  CHECK(c.receive(setpoint(3, 0.2, there + 1.9, 0.4), 2.0) == SetpointVerdict::kAccepted);
  CHECK(c.counters().accepted == 2);
  CHECK(c.counters().rejected == 1);
  CHECK(c.counters().ignored == 1);
}

TEST_CASE("the actuators follow a first-order lag, their rate limit and their dead time") {
  SECTION("first-order lag: 1 - 1/e of a small step after one time constant") {
    const Arm arm = oneSection(", time_constant: 0.3", 1000.0);
    ArmDynamics d(arm, kRest);
    d.setTarget(Configuration({0.1}, {0.4}), 0.0);
    d.advance(0.3);
    CHECK(d.measured().kappa[0] == Approx(0.1 * (1.0 - std::exp(-1.0))).epsilon(1e-3));
    d.advance(3.0);
    CHECK(d.measured().kappa[0] == Approx(0.1 * (1.0 - std::exp(-10.0))).epsilon(1e-3));
  }
  SECTION("rate limit: a large step is a ramp at the rate") {
    const Arm arm = oneSection(", time_constant: 0");
    ArmDynamics d(arm, kRest);
    d.setTarget(Configuration({4.0}, {0.6}), 0.0);
    d.advance(1.5);
    CHECK(d.measured().kappa[0] == Approx(1.5));
    CHECK(d.measured().length[0] == Approx(0.55));
    d.advance(10.0);
    CHECK(d.measured().kappa[0] == Approx(4.0));
  }
  SECTION("dead time: nothing moves before it") {
    const Arm arm = oneSection(", dead_time: 0.25");
    ArmDynamics d(arm, kRest);
    d.setTarget(Configuration({0.1}, {0.4}), 1.0);
    d.advance(1.249);
    CHECK(d.measured().kappa[0] == 0.0);
    d.advance(1.4);
    CHECK(d.measured().kappa[0] > 0.0);
  }
  SECTION("the default arm settles on a held setpoint within about a second") {
    const Arm arm = loadArm("octarm");
    const Configuration start = arm.midConfiguration();
    Configuration target = start;
    target.kappa[2] += 0.1;
    target.length[0] += 0.002;
    ArmDynamics d(arm, start);
    d.setTarget(target, 0.0);
    d.advance(1.0);
    CHECK(std::abs(d.measured().kappa[2] - target.kappa[2]) < 0.01 * 0.1);
    CHECK(std::abs(d.measured().length[0] - target.length[0]) < 0.01 * 0.002);
  }
  SECTION("a stuck arm does not move") {
    const Arm arm = oneSection();
    ArmDynamics d(arm, kRest);
    d.setStuck(true);
    d.setTarget(Configuration({1.0}, {0.5}), 0.0);
    d.advance(5.0);
    CHECK(d.measured().kappa[0] == 0.0);
  }
}
