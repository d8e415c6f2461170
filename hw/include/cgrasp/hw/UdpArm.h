/// \file UdpArm.h
/// The host's end of the wire protocol (CONVENTIONS.md §8) as an ArmInterface: write()
/// sends the command as one SETPOINT or STOP datagram to the arm's controller, read()
/// collects every STATE that arrived since the previous read. Datagrams that do not
/// decode, or come from another address, are dropped and counted.
#pragma once

#include <memory>

#include "cgrasp/hw/ArmInterface.h"
#include "cgrasp/hw/UdpEndpoint.h"

namespace cgrasp {

class UdpArm : public ArmInterface {
 public:
  /// An arm whose controller listens at `controller`; the host's socket binds `local`
  /// (default: any address and port) on configure().
  UdpArm(const Arm& arm, const UdpEndpoint& controller, std::optional<UdpEndpoint> local = {});

  /// Datagrams dropped so far (wrong size, magic, version, type, N, CRC or sender).
  uint64_t malformed() const { return malformed_; }
  /// Blocks until a datagram is pending or `seconds` pass: lets a caller wait for the
  /// first STATE without spinning.
  bool waitForData(double seconds);

 protected:
  HardwareStatus onConfigure() override;
  void onError(const std::string& reason) override;
  HardwareStatus doRead(double time, double period, std::vector<ArmState>& out) override;
  HardwareStatus doWrite(const ArmCommand& command, double time, double period) override;

 private:
  bool sendStop(uint32_t seq);
  UdpEndpoint controller_;
  std::optional<UdpEndpoint> local_;
  std::unique_ptr<UdpSocket> socket_;
  uint64_t malformed_ = 0;
  uint32_t last_seq_ = 0;
};

}  // namespace cgrasp
