// The hardware layer's costs: encoding and decoding one wire message (CONVENTIONS.md §8),
// and how late the follower's ticks leave in real time, at 100 Hz and 1 kHz, streaming
// over loopback UDP to the simulated controller (both in this process, each on its own
// thread). Run it with the other core busy to see the loaded case (docs/BENCHMARKS.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/hw/UdpArm.h"
#include "cgrasp/hw/UdpArmController.h"
#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
wire::Message sampleMessage() {
  wire::Message m;
  m.type = wire::MessageType::kState;
  m.seq = 1234;
  m.flags = wire::kActive;
  m.time = 12.5;
  m.q = Configuration({0.3, 3.5, 4.0}, {0.31, 0.32, 0.45});
  return m;
}

void BM_EncodeMessage(benchmark::State& state) {
  const wire::Message m = sampleMessage();
  uint8_t buffer[wire::messageSize(3)];
  for (auto _ : state) {
    benchmark::DoNotOptimize(wire::encode(m, buffer));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_EncodeMessage);

void BM_DecodeMessage(benchmark::State& state) {
  const std::vector<uint8_t> bytes = wire::encode(sampleMessage());
  wire::Message out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(wire::decode(bytes.data(), bytes.size(), 3, out));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DecodeMessage);

// One real-time run of `seconds` of trajectory at the given rate (Hz).
void BM_FollowerLateness(benchmark::State& state) {
  const double period = 1.0 / static_cast<double>(state.range(0));
  const double seconds = 10.0;
  const Arm arm = loadArm("octarm");
  const Configuration a{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}};
  Configuration b = a;
  b.kappa[2] = 0.5 * seconds;  // section 3's rate of 1 /(m s): about `seconds` long
  const Trajectory traj = TimeParameterizer(arm).parameterize({a, b}, period);
  FollowReport report;
  for (auto _ : state) {
    UdpArmControllerOptions options;
    options.tick = std::max(period, 0.001);
    UdpArmController controller(arm, parseUdpEndpoint("127.0.0.1:0", "bench", true), a, options);
    std::atomic<bool> stop{false};
    std::thread server([&] { controller.run(stop); });
    UdpArm udp(arm, controller.local());
    SteadyClock clock;
    FollowerOptions fo;
    fo.silence_timeout = 1.0;  // measure lateness, do not abort on it
    report = TrajectoryFollower(udp, clock, fo).follow(traj);
    stop = true;
    server.join();
  }
  state.counters["ticks"] = static_cast<double>(report.lateness.size());
  state.counters["late_median_us"] = 1e6 * report.latenessQuantile(0.5);
  state.counters["late_p99_us"] = 1e6 * report.latenessQuantile(0.99);
  state.counters["late_max_us"] = 1e6 * report.latenessQuantile(1.0);
  state.counters["late_ticks"] = static_cast<double>(report.late_ticks);
  state.counters["skipped"] = static_cast<double>(report.skipped_ticks);
  state.counters["reached"] = report.reached() ? 1.0 : 0.0;
}
BENCHMARK(BM_FollowerLateness)->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);
}  // namespace

BENCHMARK_MAIN();
