// Both ends of the wire protocol over loopback: the host (UdpArm + follower) against the
// simulated controller, and each end against a scripted peer that injects §8's faults.
// Deadlines are generous (seconds) wherever the test is not about a timeout, so that the
// tests pass on a loaded two-core machine.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <functional>
#include <thread>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/hw/UdpArmController.h"
#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
const Arm& octarm() {
  static const Arm arm = loadArm("octarm");
  return arm;
}

UdpEndpoint loopback(uint16_t port = 0) {
  return parseUdpEndpoint("127.0.0.1:" + std::to_string(port), "test", true);
}

Trajectory shortTrajectory() {
  const Configuration a{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  const Configuration b{{0.2, 3.55, 0.6}, {0.305, 0.30, 0.40}};
  return TimeParameterizer(octarm()).parameterize({a, b}, 0.01);
}

FollowerOptions patientOptions() {
  FollowerOptions o;
  o.silence_timeout = 2.0;
  o.connect_timeout = 5.0;
  o.tracking_duration = 2.0;
  return o;
}

/// The controller in a thread of its own for the length of a test.
struct ControllerThread {
  UdpArmController controller;
  std::atomic<bool> stop{false};
  std::thread thread;
  ControllerThread(const Configuration& start, UdpArmControllerOptions options = {})
      : controller(octarm(), loopback(), start, options),
        thread([this] { controller.run(stop); }) {}
  ~ControllerThread() {
    stop = true;
    thread.join();
  }
};

/// A scripted peer: a raw socket speaking (or garbling) the protocol.
struct Peer {
  UdpSocket socket{loopback()};
  /// Waits up to `seconds` for one datagram.
  std::optional<std::vector<uint8_t>> receive(double seconds, UdpEndpoint* from = nullptr) {
    if (!socket.waitReadable(seconds)) return std::nullopt;
    std::vector<uint8_t> buffer(2048);
    const long got = socket.receive(buffer.data(), buffer.size(), from);
    if (got < 0) return std::nullopt;
    buffer.resize(static_cast<size_t>(got));
    return buffer;
  }
  std::optional<wire::Message> receiveMessage(double seconds, UdpEndpoint* from = nullptr) {
    while (auto d = receive(seconds, from)) {
      wire::Message m;
      if (wire::decode(d->data(), d->size(), 3, m) == wire::DecodeStatus::kOk) return m;
    }
    return std::nullopt;
  }
  void send(const wire::Message& m, const UdpEndpoint& to) {
    const auto bytes = wire::encode(m);
    socket.sendTo(bytes.data(), bytes.size(), to);
  }
};

/// Waits until `condition` holds, at most `seconds`: the peer's last datagram may still be
/// in flight when the call that sent it returns.
template <class Condition>
bool eventually(Condition condition, double seconds = 10.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::yield();
  }
  return true;
}

wire::Message message(wire::MessageType type, uint32_t seq, double time, const Configuration& q,
                      uint16_t flags = 0) {
  wire::Message m;
  m.type = type;
  m.seq = seq;
  m.time = time;
  m.q = q;
  m.flags = flags;
  return m;
}
}  // namespace

TEST_CASE("host and simulated controller over loopback: the arm reaches the goal") {
  const Trajectory traj = shortTrajectory();
  ControllerThread server(traj.points.front().q);
  UdpArm arm(octarm(), server.controller.local());
  SteadyClock clock;
  const FollowReport r = TrajectoryFollower(arm, clock, patientOptions()).follow(traj);
  INFO(r.message);
  REQUIRE(r.reached());
  CHECK(r.max_tracking_error < 0.05);
  CHECK(arm.malformed() == 0);
  // The first message and the last are STOPs.
  CHECK(eventually([&] { return server.controller.counters().stops == 2; }));
  const ControllerCounters c = server.controller.counters();
  CHECK(c.accepted == r.setpoints);
  CHECK(c.rejected == 0);
  CHECK(c.malformed == 0);
}

TEST_CASE("the controller drops garbage, ignores late and repeated seq, flags bad setpoints") {
  const Configuration start{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  UdpArmControllerOptions options;
  options.gate.watchdog = 5.0;  // not what this test is about
  ControllerThread server(start, options);
  const UdpEndpoint to = server.controller.local();
  Peer host;
  // Garbage first: no peer is learnt from it, so no STATE comes.
  const std::vector<uint8_t> junk(100, 0xAB);
  host.socket.sendTo(junk.data(), junk.size(), to);
  host.socket.sendTo(junk.data(), 7, to);
  CHECK_FALSE(host.receive(0.3));
  host.send(message(wire::MessageType::kStop, 1, 0.0, start), to);
  auto st = host.receiveMessage(5.0);
  REQUIRE(st);
  CHECK(st->type == wire::MessageType::kState);
  CHECK((st->flags & wire::kHolding) != 0);
  CHECK((st->q.kappa - start.kappa).norm() < 1e-12);
  host.send(message(wire::MessageType::kSetpoint, 5, 0.0, start), to);
  host.send(message(wire::MessageType::kSetpoint, 5, 0.01, start), to);  // repeated
  host.send(message(wire::MessageType::kSetpoint, 4, 0.02, start), to);  // late
  Configuration far = start;
  far.kappa[2] = 7.9;  // within range, far beyond 2 s of rate... but not the first setpoint:
  host.send(message(wire::MessageType::kSetpoint, 6, 0.03, far), to);  // too fast: REJECTED
  bool saw_rejected = false;
  for (int i = 0; i < 500 && !saw_rejected; ++i) {
    st = host.receiveMessage(5.0);
    REQUIRE(st);
    saw_rejected = (st->flags & wire::kRejected) != 0;
    if (saw_rejected) CHECK(st->seq == 5);
  }
  CHECK(saw_rejected);
  const ControllerCounters c = server.controller.counters();
  CHECK(c.malformed == 2);
  CHECK(c.accepted == 1);
  CHECK(c.ignored == 2);
  CHECK(c.rejected == 1);
  CHECK(c.stops == 1);
}

TEST_CASE("the host aborts on each fault a controller can show, and sends STOP") {
  const Trajectory traj = shortTrajectory();
  const Configuration start = traj.points.front().q;
  SteadyClock clock;

  SECTION("a stuck arm: tracking error") {
    ControllerThread server(start);
    server.controller.setStuck(true);
    UdpArm arm(octarm(), server.controller.local());
    FollowerOptions o = patientOptions();
    o.tracking_limit = 0.005;
    o.tracking_duration = 0.2;
    const FollowReport r = TrajectoryFollower(arm, clock, o).follow(traj);
    CHECK(r.outcome == FollowOutcome::kTrackingError);
    CHECK(eventually([&] { return server.controller.counters().stops == 2; }));
  }

  SECTION("a silent controller") {
    ControllerThread server(start);
    server.controller.setSilent(true);
    UdpArm arm(octarm(), server.controller.local());
    FollowerOptions o;
    o.connect_timeout = 0.3;
    const FollowReport r = TrajectoryFollower(arm, clock, o).follow(traj);
    CHECK(r.outcome == FollowOutcome::kSilence);
    CHECK(r.setpoints == 0);
  }

  // The scripted controllers: answer each message with a STATE built by `reply`.
  auto scripted = [&](std::function<std::optional<wire::Message>(const wire::Message&, int)> reply,
                      FollowerOptions o) {
    Peer arm_side;
    std::atomic<bool> done{false};
    std::vector<wire::Message> got;
    std::thread t([&] {
      int index = 0;
      UdpEndpoint host;
      while (!done) {
        auto m = arm_side.receiveMessage(0.05, &host);
        if (!m) continue;
        got.push_back(*m);
        if (auto answer = reply(*m, index++)) arm_side.send(*answer, host);
      }
    });
    UdpArm arm(octarm(), arm_side.socket.local());
    const FollowReport r = TrajectoryFollower(arm, clock, o).follow(traj);
    done = true;
    t.join();
    return std::make_pair(r, got);
  };

  SECTION("REJECTED") {
    auto [r, got] = scripted(
        [&](const wire::Message& m, int i) {
          return message(wire::MessageType::kState, m.seq, 0.0, start,
                         i >= 10 ? wire::kActive | wire::kRejected : wire::kActive);
        },
        patientOptions());
    CHECK(r.outcome == FollowOutcome::kRejected);
    REQUIRE_FALSE(got.empty());
    CHECK(got.back().type == wire::MessageType::kStop);
  }

  SECTION("an arm away from the start: no setpoint is sent") {
    Configuration away = start;
    away.length[0] += 0.08;
    auto [r, got] = scripted(
        [&](const wire::Message&, int) {
          return message(wire::MessageType::kState, 0, 0.0, away, wire::kHolding);
        },
        patientOptions());
    CHECK(r.outcome == FollowOutcome::kAwayFromStart);
    for (const auto& m : got) CHECK(m.type == wire::MessageType::kStop);
  }

  SECTION("garbage only: every datagram dropped, then silence") {
    Peer arm_side;
    std::atomic<bool> done{false};
    std::thread t([&] {
      UdpEndpoint host;
      std::vector<uint8_t> junk = wire::encode(message(wire::MessageType::kState, 1, 0, start));
      junk[50] ^= 1;  // CRC now wrong
      while (!done) {
        if (arm_side.receive(0.05, &host)) arm_side.socket.sendTo(junk.data(), junk.size(), host);
      }
    });
    UdpArm arm(octarm(), arm_side.socket.local());
    FollowerOptions o;
    o.connect_timeout = 0.5;
    const FollowReport r = TrajectoryFollower(arm, clock, o).follow(traj);
    done = true;
    t.join();
    CHECK(r.outcome == FollowOutcome::kSilence);
    CHECK(arm.malformed() >= 1);
  }

  SECTION("a controller that goes quiet mid-run: silence") {
    auto [r, got] = scripted(
        [&](const wire::Message& m, int i) -> std::optional<wire::Message> {
          if (i > 20) return std::nullopt;
          return message(wire::MessageType::kState, m.seq, 0.0, m.seq > 1 ? m.q : start,
                         wire::kActive);
        },
        [] {
          FollowerOptions o;
          o.silence_timeout = 1.0;  // long enough for a loaded machine, short for the test
          return o;
        }());
    CHECK(r.outcome == FollowOutcome::kSilence);
    CHECK(r.setpoints >= 20);
    CHECK(got.back().type == wire::MessageType::kStop);
  }
}

TEST_CASE("bad addresses are one-line input errors") {
  CHECK_THROWS_AS(parseUdpEndpoint("127.0.0.1", "--udp"), InputError);
  CHECK_THROWS_AS(parseUdpEndpoint("127.0.0.1:0", "--udp"), InputError);
  CHECK_THROWS_AS(parseUdpEndpoint("127.0.0.1:70000", "--udp"), InputError);
  CHECK_THROWS_AS(parseUdpEndpoint("127.0.0.1:12ab", "--udp"), InputError);
  CHECK_THROWS_AS(parseUdpEndpoint("no.such.host.invalid:9000", "--udp"), InputError);
  CHECK(parseUdpEndpoint("127.0.0.1:0", "--udp", true).port() == 0);
  CHECK(parseUdpEndpoint("localhost:9000", "--udp").toString() == "127.0.0.1:9000");
  UdpSocket taken(loopback());
  try {
    UdpSocket again(taken.local());
    FAIL("a bound port was bound twice");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(taken.local().toString()) != std::string::npos);
  }
}
