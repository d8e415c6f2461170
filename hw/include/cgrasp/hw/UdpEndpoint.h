/// \file UdpEndpoint.h
/// A UDP address given as HOST:PORT on the command line, and the small socket wrapper
/// that both ends of the wire protocol use.
#pragma once

#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace cgrasp {

/// An IPv4 address and port.
struct UdpEndpoint {
  sockaddr_in address{};
  /// "127.0.0.1:9000".
  std::string toString() const;
  uint16_t port() const;
};

/// Parses HOST:PORT (HOST numeric IPv4 or a name that resolves to one, PORT 0-65535;
/// 0 only when `allow_any_port`). Throws InputError naming `option` and the text.
UdpEndpoint parseUdpEndpoint(const std::string& text, const std::string& option,
                             bool allow_any_port = false);

/// A non-blocking UDP socket that closes itself.
class UdpSocket {
 public:
  /// A socket bound to `local` (port 0: any free port). Throws InputError when the
  /// address cannot be bound (in use, not on this machine).
  explicit UdpSocket(const UdpEndpoint& local);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// The address it is bound to (with the port the system chose).
  UdpEndpoint local() const;
  /// Sends one datagram; false (with errno) if the system refused it.
  bool sendTo(const uint8_t* data, size_t size, const UdpEndpoint& to);
  /// Receives one pending datagram into `buffer`; -1 when none is pending. Datagrams
  /// larger than `capacity` are truncated (and so fail the size check).
  long receive(uint8_t* buffer, size_t capacity, UdpEndpoint* from);
  /// Waits until a datagram is pending or `seconds` have passed (interrupted by signals).
  bool waitReadable(double seconds);

 private:
  int fd_ = -1;
};

}  // namespace cgrasp
