#include "cgrasp/hw/TrajectorySink.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cgrasp/kinematics/InputError.h"

namespace cgrasp {

CsvTrajectoryWriter::CsvTrajectoryWriter(std::string path) : path_(std::move(path)) {}

void CsvTrajectoryWriter::send(const Trajectory& trajectory) {
  std::ofstream out(path_);
  if (!out) throw InputError(path_ + ": cannot write trajectory file");
  const int n = trajectory.points.empty() ? 0 : trajectory.points.front().q.sections();
  out << "time";
  for (int i = 1; i <= n; ++i) out << ",kappa" << i << ",length" << i;
  for (int i = 1; i <= n; ++i) out << ",kappa_rate" << i << ",length_rate" << i;
  out << '\n' << std::setprecision(12);
  for (const auto& p : trajectory.points) {
    out << p.time;
    for (int i = 0; i < n; ++i) out << ',' << p.q.kappa[i] << ',' << p.q.length[i];
    for (int i = 0; i < n; ++i) out << ',' << p.rate.kappa[i] << ',' << p.rate.length[i];
    out << '\n';
  }
  if (!out) throw InputError(path_ + ": cannot write trajectory file");
}

UdpSetpointStreamer::UdpSetpointStreamer(std::string host, int port, bool realtime)
    : host_(std::move(host)), port_(port), realtime_(realtime) {
  if (port_ <= 0 || port_ > 65535)
    throw InputError("udp port " + std::to_string(port_) + " is not valid");
  in_addr probe{};
  if (inet_pton(AF_INET, host_.c_str(), &probe) != 1) {
    throw InputError("udp host '" + host_ + "' is not a numeric IPv4 address");
  }
  socket_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (socket_ < 0) throw std::runtime_error(std::string("udp socket: ") + std::strerror(errno));
}

UdpSetpointStreamer::~UdpSetpointStreamer() {
  if (socket_ >= 0) ::close(socket_);
}

void UdpSetpointStreamer::send(const Trajectory& trajectory) {
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<uint16_t>(port_));
  inet_pton(AF_INET, host_.c_str(), &to.sin_addr);
  const auto begin = std::chrono::steady_clock::now();
  std::vector<double> packet;
  double sequence = 0.0;
  for (const auto& p : trajectory.points) {
    if (realtime_) std::this_thread::sleep_until(begin + std::chrono::duration<double>(p.time));
    packet.assign({sequence++, p.time});
    for (int i = 0; i < p.q.sections(); ++i) packet.push_back(p.q.kappa[i]);
    for (int i = 0; i < p.q.sections(); ++i) packet.push_back(p.q.length[i]);
    const auto bytes = static_cast<ssize_t>(packet.size() * sizeof(double));
    if (::sendto(socket_, packet.data(), static_cast<size_t>(bytes), 0,
                 reinterpret_cast<const sockaddr*>(&to), sizeof(to)) != bytes) {
      throw std::runtime_error(std::string("udp send to ") + host_ + ": " + std::strerror(errno));
    }
  }
}

}  // namespace cgrasp
