// A million corrupted datagrams through the parser and the controller's rules (run under
// ASan and UBSan in CI): nothing crashes, nothing corrupt is accepted, and whatever
// decodes re-encodes to the very same bytes.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>

#include "cgrasp/hw/SimulatedController.h"
#include "cgrasp/hw/WireProtocol.h"
#include "cgrasp/kinematics/ArmFile.h"

using namespace cgrasp;

namespace {
void reseal(std::vector<uint8_t>& bytes) {
  if (bytes.size() < 4) return;
  const uint32_t crc = wire::crc32(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<uint8_t>(crc >> (8 * i));
}

size_t mutations() {
  const char* env = std::getenv("CGRASP_WIRE_MUTATIONS");
  return env ? static_cast<size_t>(std::strtoull(env, nullptr, 10)) : 1000000;
}
}  // namespace

TEST_CASE("a million mutated datagrams: no crash, nothing corrupt accepted") {
  const Arm arm = loadArm("octarm");
  const Configuration start = arm.midConfiguration();
  SimulatedController controller(arm, start);
  std::mt19937_64 rng(2026);
  const double specials[] = {NAN, INFINITY, -INFINITY, 1e308, -1e308, 0.0, -0.0, 5e-324};
  wire::Message base;
  base.type = wire::MessageType::kSetpoint;
  base.q = start;
  size_t decoded = 0, decoded_states = 0, accepted_by_crc_luck = 0;
  const size_t total = mutations();
  double now = 0.0;
  for (size_t trial = 0; trial < total; ++trial) {
    base.seq = static_cast<uint32_t>(trial + 1);
    base.time = 0.01 * static_cast<double>(trial);
    const std::vector<uint8_t> original = wire::encode(base);
    std::vector<uint8_t> bytes = original;
    const int kind = static_cast<int>(rng() % 6);
    switch (kind) {
      case 0:  // flip 1-8 random bits
        for (int f = 1 + static_cast<int>(rng() % 8); f > 0; --f)
          bytes[rng() % bytes.size()] ^= static_cast<uint8_t>(1u << (rng() % 8));
        break;
      case 1:  // truncate or extend
        bytes.resize(rng() % 200);
        break;
      case 2:  // random bytes of a random size
        bytes.resize(rng() % 256);
        for (auto& b : bytes) b = static_cast<uint8_t>(rng());
        break;
      case 3:  // any header field rewritten, CRC made good: only the field check stops it
        bytes[4 + rng() % 12] = static_cast<uint8_t>(rng());
        reseal(bytes);
        break;
      case 4: {  // a special double anywhere in the payload, CRC made good
        const double v = specials[rng() % 8];
        std::memcpy(bytes.data() + 16 + 8 * (rng() % 10), &v, 8);
        reseal(bytes);
        break;
      }
      default: {  // random values, CRC good: the controller's rules must hold the line
        for (size_t b = 16; b + 4 < bytes.size(); ++b) bytes[b] = static_cast<uint8_t>(rng());
        reseal(bytes);
        break;
      }
    }
    wire::Message m;
    const wire::DecodeStatus status = wire::decode(bytes.data(), bytes.size(), 3, m);
    if (status != wire::DecodeStatus::kOk) {
      controller.countMalformed();
      continue;
    }
    ++decoded;
    decoded_states += m.type == wire::MessageType::kState;
    if (kind <= 2 && bytes != original) ++accepted_by_crc_luck;
    // Whatever decodes is a well-formed message: it re-encodes to the same bytes.
    REQUIRE(wire::encode(m) == bytes);
    now += 0.001;
    if (controller.receive(m, now) == SetpointVerdict::kAccepted) {
      REQUIRE(arm.admits(m.q, 1e-9));
    }
    const wire::Message state = controller.tick(now);
    for (int i = 0; i < 3; ++i) {
      REQUIRE(std::isfinite(state.q.kappa[i]));
      REQUIRE(std::isfinite(state.q.length[i]));
    }
    REQUIRE(arm.admits(state.q, 1e-9));
  }
  // The CRC caught the blind corruptions (a 32-bit CRC catches all bursts up to 32 bits).
  CHECK(accepted_by_crc_luck == 0);
  CHECK(decoded > total / 10);
  const ControllerCounters& c = controller.counters();
  CHECK(c.received == total);
  // A STATE is well formed but not for a controller: it is dropped and counted too.
  CHECK(c.malformed == total - decoded + decoded_states);
}
