// The wire protocol's bytes (CONVENTIONS.md §8) against a hand-written dump and zlib.
#include <zlib.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "cgrasp/hw/WireProtocol.h"

using namespace cgrasp;
using namespace cgrasp::wire;

namespace {
uint32_t zlibCrc(const uint8_t* data, size_t size) {
  return static_cast<uint32_t>(::crc32(0L, data, static_cast<uInt>(size)));
}

Message sampleSetpoint() {
  Message m;
  m.type = MessageType::kSetpoint;
  m.seq = 1;
  m.time = 0.5;
  m.q = Configuration({1.0, -2.0, 0.0}, {0.25, 0.5, 1.0});
  return m;
}
}  // namespace

TEST_CASE("a SETPOINT's bytes are the layout of §8, written out by hand") {
  // Bytes 0..95 of SETPOINT seq 1, t = 0.5 s, kappa (1, -2, 0), length (0.25, 0.5, 1),
  // phi 0, for three sections: IEEE 754 doubles, little-endian.
  const uint8_t expected[96] = {
      0x43, 0x47, 0x52, 0x41,                          // "CGRA"
      0x01, 0x00,                                      // version 1
      0x01, 0x00,                                      // type 1 SETPOINT
      0x01, 0x00, 0x00, 0x00,                          // seq 1
      0x03, 0x00,                                      // N = 3
      0x00, 0x00,                                      // flags
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F,  // time 0.5
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // kappa_1 1.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xC0,  // kappa_2 -2.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // kappa_3 0.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xD0, 0x3F,  // length_1 0.25
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F,  // length_2 0.5
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF0, 0x3F,  // length_3 1.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // phi_1
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // phi_2
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // phi_3
  };
  const std::vector<uint8_t> bytes = encode(sampleSetpoint());
  REQUIRE(bytes.size() == 100);
  CHECK(messageSize(3) == 100);
  CHECK(std::memcmp(bytes.data(), expected, sizeof(expected)) == 0);
  const uint32_t crc = zlibCrc(expected, sizeof(expected));
  CHECK(bytes[96] == (crc & 0xFF));
  CHECK(bytes[97] == ((crc >> 8) & 0xFF));
  CHECK(bytes[98] == ((crc >> 16) & 0xFF));
  CHECK(bytes[99] == ((crc >> 24) & 0xFF));
}

TEST_CASE("the CRC is zlib's crc32") {
  const char* check = "123456789";
  CHECK(wire::crc32(reinterpret_cast<const uint8_t*>(check), 9) == 0xCBF43926u);
  CHECK(wire::crc32(nullptr, 0) == 0u);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<uint8_t> data(static_cast<size_t>(rng() % 300));
    for (auto& b : data) b = static_cast<uint8_t>(rng());
    CHECK(wire::crc32(data.data(), data.size()) == zlibCrc(data.data(), data.size()));
  }
}

TEST_CASE("a message decodes to what was encoded, for every type and section count") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int n = 1; n <= kMaxSections; ++n) {
    for (MessageType type : {MessageType::kSetpoint, MessageType::kState, MessageType::kStop}) {
      Message m;
      m.type = type;
      m.seq = static_cast<uint32_t>(rng());
      m.flags = static_cast<uint16_t>(rng());
      m.time = u(rng);
      m.q = Configuration(n);
      for (int i = 0; i < n; ++i) {
        m.q.kappa[i] = u(rng);
        m.q.length[i] = u(rng);
        m.q.phi[i] = u(rng);
      }
      const auto bytes = encode(m);
      REQUIRE(bytes.size() == messageSize(n));
      Message back;
      REQUIRE(decode(bytes.data(), bytes.size(), n, back) == DecodeStatus::kOk);
      CHECK(back.type == m.type);
      CHECK(back.seq == m.seq);
      CHECK(back.flags == m.flags);
      CHECK(back.time == m.time);
      CHECK(back.q.kappa == m.q.kappa);
      CHECK(back.q.length == m.q.length);
      CHECK(back.q.phi == m.q.phi);
    }
  }
}

TEST_CASE("every malformed datagram is classified and leaves the output untouched") {
  const std::vector<uint8_t> good = encode(sampleSetpoint());
  auto status = [](std::vector<uint8_t> bytes, int n = 3) {
    Message out;
    out.seq = 12345;
    const DecodeStatus s = decode(bytes.data(), bytes.size(), n, out);
    if (s != DecodeStatus::kOk) CHECK(out.seq == 12345u);
    return s;
  };
  // Re-seal with a correct CRC, so that only the field under test is wrong.
  auto resealed = [](std::vector<uint8_t> bytes) {
    const uint32_t crc = zlibCrc(bytes.data(), bytes.size() - 4);
    for (int i = 0; i < 4; ++i) bytes[bytes.size() - 4 + i] = static_cast<uint8_t>(crc >> (8 * i));
    return bytes;
  };
  CHECK(status(good) == DecodeStatus::kOk);
  CHECK(status({good.begin(), good.end() - 1}) == DecodeStatus::kWrongSize);
  auto longer = good;
  longer.push_back(0);
  CHECK(status(longer) == DecodeStatus::kWrongSize);
  CHECK(status(good, 2) == DecodeStatus::kWrongSize);
  CHECK(status({}) == DecodeStatus::kWrongSize);
  auto bad = good;
  bad[0] = 'X';
  CHECK(status(resealed(bad)) == DecodeStatus::kWrongMagic);
  bad = good;
  bad[4] = 2;
  CHECK(status(resealed(bad)) == DecodeStatus::kWrongVersion);
  for (uint8_t type : {0, 4, 255}) {
    bad = good;
    bad[6] = type;
    CHECK(status(resealed(bad)) == DecodeStatus::kWrongType);
  }
  bad = good;
  bad[12] = 2;
  CHECK(status(resealed(bad)) == DecodeStatus::kWrongSections);
  for (size_t byte : {0u, 20u, 50u, 95u, 96u, 99u}) {
    bad = good;
    bad[byte] ^= 0x10;
    CHECK(status(bad) != DecodeStatus::kOk);
  }
}
