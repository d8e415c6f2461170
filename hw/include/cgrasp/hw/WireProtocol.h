/// \file WireProtocol.h
/// The arm's UDP wire protocol, version 1 (CONVENTIONS.md §8): one fixed-size,
/// little-endian, unpadded message per datagram, closed by an IEEE CRC-32, so that a
/// Simulink "Byte Unpack" block on the arm's real-time box reads it field by field.
///
/// Encoding and decoding are pure functions on byte buffers: no sockets, no allocation
/// on the decode path, and every malformed datagram is classified, never trusted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp::wire {

constexpr std::array<char, 4> kMagic = {'C', 'G', 'R', 'A'};
constexpr uint16_t kVersion = 1;

/// Message types of the protocol.
enum class MessageType : uint16_t { kSetpoint = 1, kState = 2, kStop = 3 };

/// STATE flag bits.
enum StateFlag : uint16_t {
  kActive = 1u << 0,    ///< tracking setpoints
  kHolding = 1u << 1,   ///< stopped: after STOP or the controller's watchdog
  kRejected = 1u << 2,  ///< a SETPOINT was refused since the previous STATE
  kFault = 1u << 3,     ///< the controller reports a fault
};

/// Size in bytes of a message for an arm of `sections` sections: 28 + 24 N.
constexpr size_t messageSize(int sections) {
  return 28 + 24 * static_cast<size_t>(sections);
}

/// One decoded message. `q` holds kappa, length and phi of every section.
struct Message {
  MessageType type = MessageType::kSetpoint;
  uint32_t seq = 0;
  uint16_t flags = 0;
  double time = 0.0;
  Configuration q;
};

/// Why a datagram was dropped; kOk when it decoded.
enum class DecodeStatus {
  kOk,
  kWrongSize,
  kWrongMagic,
  kWrongVersion,
  kWrongType,
  kWrongSections,
  kWrongCrc
};

/// A short name of the status ("wrong CRC", ...), for counters and logs.
std::string describe(DecodeStatus status);

/// CRC-32 as zlib's crc32() computes it (IEEE 802.3, reflected, init and xor 0xFFFFFFFF).
uint32_t crc32(const uint8_t* data, size_t size);

/// Writes `message` for an arm of `message.q.sections()` sections into `out`, which must
/// hold messageSize(N) bytes. Returns the bytes written.
size_t encode(const Message& message, uint8_t* out);
/// The encoded message as a new buffer.
std::vector<uint8_t> encode(const Message& message);

/// Decodes one datagram of `size` bytes for an arm of `sections` sections into `out`.
/// Checks, in this order, size, magic, version, type, N and CRC; `out` is written only
/// on kOk.
DecodeStatus decode(const uint8_t* data, size_t size, int sections, Message& out);

}  // namespace cgrasp::wire
