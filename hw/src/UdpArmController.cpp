#include "cgrasp/hw/UdpArmController.h"

#include <chrono>
#include <cmath>

namespace cgrasp {

namespace {
double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

UdpArmController::UdpArmController(const Arm& arm, const UdpEndpoint& listen,
                                   const Configuration& start, UdpArmControllerOptions options)
    : arm_(arm),
      options_(options),
      socket_(std::make_unique<UdpSocket>(listen)),
      controller_(arm, start, 0.0, options.gate),
      epoch_(steadySeconds()) {}

double UdpArmController::now() const {
  return steadySeconds() - epoch_;
}

ControllerCounters UdpArmController::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return controller_.counters();
}

void UdpArmController::setStuck(bool stuck) {
  std::lock_guard<std::mutex> lock(mutex_);
  controller_.dynamics().setStuck(stuck);
}

void UdpArmController::setFault(bool fault) {
  std::lock_guard<std::mutex> lock(mutex_);
  controller_.gate().setFault(fault);
}

void UdpArmController::serve(double t) {
  uint8_t buffer[wire::messageSize(kMaxSections) + 64];
  UdpEndpoint from;
  wire::Message m;
  for (;;) {
    const long got = socket_->receive(buffer, sizeof(buffer), &from);
    if (got < 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (wire::decode(buffer, static_cast<size_t>(got), arm_.sectionCount(), m) !=
        wire::DecodeStatus::kOk) {
      controller_.countMalformed();
      continue;
    }
    if (m.type != wire::MessageType::kState) peer_ = from;
    controller_.receive(m, t);
  }
}

void UdpArmController::run(const std::atomic<bool>& stop) {
  double next_tick = now() + options_.tick;
  uint8_t buffer[wire::messageSize(kMaxSections)];
  while (!stop.load()) {
    const double wait = next_tick - now();
    if (wait > 0.0) socket_->waitReadable(std::min(wait, options_.tick));
    serve(now());
    const double t = now();
    if (t < next_tick) continue;
    // A late tick is sent at once; ticks missed altogether are not made up.
    next_tick += options_.tick * std::max(1.0, std::floor((t - next_tick) / options_.tick) + 1.0);
    wire::Message state;
    std::optional<UdpEndpoint> peer;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      state = controller_.tick(t);
      peer = peer_;
    }
    if (peer && !silent_.load()) {
      const size_t size = wire::encode(state, buffer);
      socket_->sendTo(buffer, size, *peer);
    }
  }
}

}  // namespace cgrasp
