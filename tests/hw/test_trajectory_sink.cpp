#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <string>

#include "cgrasp/hw/TrajectorySink.h"
#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/InputError.h"

using namespace cgrasp;

namespace {
Trajectory sampleTrajectory() {
  const TimeParameterizer timer(loadArm("octarm"));
  return timer.parameterize(
      {{{0.0, 3.5, 0.0}, {0.30, 0.30, 0.40}}, {{0.5, 3.6, 1.0}, {0.31, 0.30, 0.40}}}, 0.05);
}
}  // namespace

TEST_CASE("the CSV writer writes one row per setpoint") {
  const Trajectory traj = sampleTrajectory();
  const std::string path = "test_trajectory.csv";
  CsvTrajectoryWriter(path).send(traj);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  CHECK(header.rfind("time,kappa1,length1,kappa2", 0) == 0);
  size_t rows = 0;
  double last_time = -1;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    CHECK(t > last_time);
    last_time = t;
    ++rows;
  }
  CHECK(rows == traj.points.size());
  std::remove(path.c_str());
  CHECK_THROWS_AS(CsvTrajectoryWriter("/nonexistent/dir/x.csv").send(traj), InputError);
}

TEST_CASE("the UDP streamer delivers every setpoint over loopback") {
  const int receiver = ::socket(AF_INET, SOCK_DGRAM, 0);
  REQUIRE(receiver >= 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = 0;
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  REQUIRE(::bind(receiver, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0);
  socklen_t len = sizeof(addr);
  REQUIRE(::getsockname(receiver, reinterpret_cast<sockaddr*>(&addr), &len) == 0);
  timeval timeout{2, 0};
  setsockopt(receiver, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));

  const Trajectory traj = sampleTrajectory();
  UdpSetpointStreamer("127.0.0.1", ntohs(addr.sin_port), false).send(traj);
  for (size_t k = 0; k < traj.points.size(); ++k) {
    double packet[2 + 6];
    const ssize_t got = ::recv(receiver, packet, sizeof(packet), 0);
    REQUIRE(got == static_cast<ssize_t>(sizeof(packet)));
    CHECK(packet[0] == static_cast<double>(k));
    CHECK(packet[1] == traj.points[k].time);
    CHECK(packet[2 + 2] == traj.points[k].q.kappa[2]);
    CHECK(packet[2 + 3 + 1] == traj.points[k].q.length[1]);
  }
  ::close(receiver);
  CHECK_THROWS_AS(UdpSetpointStreamer("localhost", 9000), InputError);
  CHECK_THROWS_AS(UdpSetpointStreamer("127.0.0.1", 0), InputError);
}
