#include "cgrasp/hw/WireProtocol.h"

#include <cstring>

namespace cgrasp::wire {

namespace {

// Byte-wise little-endian access keeps the layout independent of the host's byte order
// and alignment (a datagram buffer has no alignment promise).
void putU16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void putU32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void putF64(uint8_t* p, double v) {
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof(bits));
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(bits >> (8 * i));
}
uint16_t getU16(const uint8_t* p) {
  return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t getU32(const uint8_t* p) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(p[i]) << (8 * i);
  return v;
}
double getF64(const uint8_t* p) {
  uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<uint64_t>(p[i]) << (8 * i);
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof(v));
  return v;
}

struct CrcTable {
  uint32_t entry[256];
  CrcTable() {
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      entry[n] = c;
    }
  }
};

}  // namespace

std::string describe(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kWrongSize:
      return "wrong size";
    case DecodeStatus::kWrongMagic:
      return "wrong magic";
    case DecodeStatus::kWrongVersion:
      return "wrong version";
    case DecodeStatus::kWrongType:
      return "wrong type";
    case DecodeStatus::kWrongSections:
      return "wrong section count";
    case DecodeStatus::kWrongCrc:
      return "wrong CRC";
  }
  return "unknown";
}

uint32_t crc32(const uint8_t* data, size_t size) {
  static const CrcTable table;
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table.entry[(c ^ data[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

size_t encode(const Message& message, uint8_t* out) {
  const int n = message.q.sections();
  std::memcpy(out, kMagic.data(), kMagic.size());
  putU16(out + 4, kVersion);
  putU16(out + 6, static_cast<uint16_t>(message.type));
  putU32(out + 8, message.seq);
  putU16(out + 12, static_cast<uint16_t>(n));
  putU16(out + 14, message.flags);
  putF64(out + 16, message.time);
  for (int i = 0; i < n; ++i) {
    putF64(out + 24 + 8 * i, message.q.kappa[i]);
    putF64(out + 24 + 8 * (n + i), message.q.length[i]);
    putF64(out + 24 + 8 * (2 * n + i), message.q.phi[i]);
  }
  const size_t body = 24 + 24 * static_cast<size_t>(n);
  putU32(out + body, crc32(out, body));
  return body + 4;
}

std::vector<uint8_t> encode(const Message& message) {
  std::vector<uint8_t> out(messageSize(message.q.sections()));
  encode(message, out.data());
  return out;
}

DecodeStatus decode(const uint8_t* data, size_t size, int sections, Message& out) {
  if (sections < 1 || sections > kMaxSections || size != messageSize(sections))
    return DecodeStatus::kWrongSize;
  if (std::memcmp(data, kMagic.data(), kMagic.size()) != 0) return DecodeStatus::kWrongMagic;
  if (getU16(data + 4) != kVersion) return DecodeStatus::kWrongVersion;
  const uint16_t type = getU16(data + 6);
  if (type < 1 || type > 3) return DecodeStatus::kWrongType;
  if (getU16(data + 12) != sections) return DecodeStatus::kWrongSections;
  const size_t body = size - 4;
  if (getU32(data + body) != crc32(data, body)) return DecodeStatus::kWrongCrc;
  out.type = static_cast<MessageType>(type);
  out.seq = getU32(data + 8);
  out.flags = getU16(data + 14);
  out.time = getF64(data + 16);
  out.q = Configuration(sections);
  for (int i = 0; i < sections; ++i) {
    out.q.kappa[i] = getF64(data + 24 + 8 * i);
    out.q.length[i] = getF64(data + 24 + 8 * (sections + i));
    out.q.phi[i] = getF64(data + 24 + 8 * (2 * sections + i));
  }
  return DecodeStatus::kOk;
}

}  // namespace cgrasp::wire
