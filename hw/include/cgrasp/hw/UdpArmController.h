/// \file UdpArmController.h
/// The arm's end of the wire protocol (CONVENTIONS.md §8) over a SimulatedController:
/// what `cgrasp arm-sim` runs. It answers the host as a real-time box would: a fixed
/// tick, one STATE per tick to the last valid sender, SETPOINTs judged by SetpointGate,
/// and every malformed datagram dropped and counted.
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>

#include "cgrasp/hw/SimulatedController.h"
#include "cgrasp/hw/UdpEndpoint.h"

namespace cgrasp {

struct UdpArmControllerOptions {
  double tick = 0.01;  ///< s between STATEs
  GateOptions gate;
};

class UdpArmController {
 public:
  /// Binds `listen` (throws InputError when it cannot: address in use, not local).
  UdpArmController(const Arm& arm, const UdpEndpoint& listen, const Configuration& start,
                   UdpArmControllerOptions options = {});

  /// The bound address (the chosen port when `listen` asked for port 0).
  UdpEndpoint local() const { return socket_->local(); }
  /// Serves until `stop` becomes true (checked at least once per tick). Thread-safe to
  /// call once; counters() and the fault switches may be used from other threads.
  void run(const std::atomic<bool>& stop);

  ControllerCounters counters() const;
  /// Fault injection for tests: stop answering, freeze the arm, or raise FAULT.
  void setSilent(bool silent) { silent_ = silent; }
  void setStuck(bool stuck);
  void setFault(bool fault);

 private:
  double now() const;
  void serve(double now);

  Arm arm_;
  UdpArmControllerOptions options_;
  std::unique_ptr<UdpSocket> socket_;
  mutable std::mutex mutex_;  ///< guards controller_
  SimulatedController controller_;
  std::optional<UdpEndpoint> peer_;
  std::atomic<bool> silent_{false};
  double epoch_;
};

}  // namespace cgrasp
