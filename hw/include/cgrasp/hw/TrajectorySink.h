/// \file TrajectorySink.h
/// Where an executed trajectory goes: a file for inspection or replay, or a live
/// setpoint stream to the arm's controller.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include "cgrasp/hw/TimeParameterization.h"

namespace cgrasp {

/// Receives a timed trajectory for execution.
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  /// Sends every setpoint of `trajectory`; throws on a transport failure.
  virtual void send(const Trajectory& trajectory) = 0;
};

/// Writes the trajectory as CSV: time, then kappa_i, length_i for every section, then
/// their rates. Loads directly into a spreadsheet, numpy or MATLAB.
class CsvTrajectoryWriter : public TrajectorySink {
 public:
  explicit CsvTrajectoryWriter(std::string path);
  void send(const Trajectory& trajectory) override;

 private:
  std::string path_;
};

/// Streams setpoints over UDP, one datagram per control tick, paced in real time.
///
/// Each datagram is a packed little-endian array of doubles
/// [sequence, time, kappa_1..kappa_N, length_1..length_N], the layout a Simulink "UDP
/// Receive" block (the paper drives the OctArm from MATLAB/Simulink through a Quanser
/// board) reads as one double vector. The controller's own calibration maps curvature
/// and length to regulator pressures.
class UdpSetpointStreamer : public TrajectorySink {
 public:
  /// `host` is a numeric IPv4 address. With `realtime` false the stream is sent as fast
  /// as possible (for replay into a simulator or a test).
  UdpSetpointStreamer(std::string host, int port, bool realtime = true);
  ~UdpSetpointStreamer() override;
  UdpSetpointStreamer(const UdpSetpointStreamer&) = delete;
  UdpSetpointStreamer& operator=(const UdpSetpointStreamer&) = delete;
  void send(const Trajectory& trajectory) override;

 private:
  int socket_ = -1;
  std::string host_;
  int port_;
  bool realtime_;
};

}  // namespace cgrasp
