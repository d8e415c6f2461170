#include "cgrasp/hw/UdpEndpoint.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

std::string UdpEndpoint::toString() const {
  char host[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address.sin_addr, host, sizeof(host));
  return std::string(host) + ":" + std::to_string(port());
}

uint16_t UdpEndpoint::port() const {
  return ntohs(address.sin_port);
}

UdpEndpoint parseUdpEndpoint(const std::string& text, const std::string& option,
                             bool allow_any_port) {
  const auto colon = text.rfind(':');
  auto bad = [&](const std::string& why) { return InputError(option + " '" + text + "': " + why); };
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
    throw bad("expected HOST:PORT");
  const std::string host = text.substr(0, colon);
  const std::string port_text = text.substr(colon + 1);
  if (port_text.size() > 5 || port_text.find_first_not_of("0123456789") != std::string::npos)
    throw bad("the port must be a number from " + std::string(allow_any_port ? "0" : "1") +
              " to 65535");
  const long port = std::stol(port_text);
  if (port > 65535 || (port == 0 && !allow_any_port))
    throw bad("the port must be a number from " + std::string(allow_any_port ? "0" : "1") +
              " to 65535");
  UdpEndpoint out;
  out.address.sin_family = AF_INET;
  out.address.sin_port = htons(static_cast<uint16_t>(port));
  if (inet_pton(AF_INET, host.c_str(), &out.address.sin_addr) == 1) return out;
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr)
    throw bad("unknown host (" + std::string(gai_strerror(rc)) + ")");
  out.address.sin_addr = reinterpret_cast<const sockaddr_in*>(found->ai_addr)->sin_addr;
  freeaddrinfo(found);
  return out;
}

UdpSocket::UdpSocket(const UdpEndpoint& local) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw InputError(std::string("udp socket: ") + std::strerror(errno));
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local.address), sizeof(local.address)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw InputError("udp " + local.toString() + ": cannot bind (" + why + ")");
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpEndpoint UdpSocket::local() const {
  UdpEndpoint out;
  socklen_t len = sizeof(out.address);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&out.address), &len);
  return out;
}

bool UdpSocket::sendTo(const uint8_t* data, size_t size, const UdpEndpoint& to) {
  const ssize_t sent = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&to.address),
                                sizeof(to.address));
  return sent == static_cast<ssize_t>(size);
}

long UdpSocket::receive(uint8_t* buffer, size_t capacity, UdpEndpoint* from) {
  sockaddr_in source{};
  socklen_t len = sizeof(source);
  for (;;) {
    const ssize_t got =
        ::recvfrom(fd_, buffer, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&source), &len);
    if (got >= 0) {
      if (from) from->address = source;
      return static_cast<long>(got);
    }
    // A refused earlier send (ICMP port unreachable) surfaces here; it is not data.
    if (errno == EINTR || errno == ECONNREFUSED) continue;
    return -1;
  }
}

bool UdpSocket::waitReadable(double seconds) {
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(std::max(0.0, seconds) * 1000.0));
  return ::poll(&p, 1, ms) > 0 && (p.revents & POLLIN);
}

}  // namespace cgrasp
