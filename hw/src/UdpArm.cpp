#include "cgrasp/hw/UdpArm.h"

#include <arpa/inet.h>

#include <cerrno>
#include <cstring>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/WireProtocol.h"

namespace cgrasp {

namespace {
bool sameAddress(const UdpEndpoint& a, const UdpEndpoint& b) {
  return a.address.sin_port == b.address.sin_port &&
         a.address.sin_addr.s_addr == b.address.sin_addr.s_addr;
}
}  // namespace

UdpArm::UdpArm(const Arm& arm, const UdpEndpoint& controller, std::optional<UdpEndpoint> local)
    : ArmInterface(arm), controller_(controller), local_(local) {}

HardwareStatus UdpArm::onConfigure() {
  UdpEndpoint any;
  any.address.sin_family = AF_INET;
  any.address.sin_addr.s_addr = htonl(INADDR_ANY);
  try {
    socket_ = std::make_unique<UdpSocket>(local_.value_or(any));
  } catch (const InputError& e) {
    return HardwareStatus::error(e.what());
  }
  return HardwareStatus::ok();
}

bool UdpArm::waitForData(double seconds) {
  return socket_ && socket_->waitReadable(seconds);
}

HardwareStatus UdpArm::doRead(double, double, std::vector<ArmState>& out) {
  if (!socket_) return HardwareStatus::error("read: the arm is not configured");
  const int n = arm().sectionCount();
  // Room for a datagram larger than ours, so that a truncated one fails the size check.
  uint8_t buffer[wire::messageSize(kMaxSections) + 64];
  UdpEndpoint from;
  wire::Message m;
  for (;;) {
    const long got = socket_->receive(buffer, sizeof(buffer), &from);
    if (got < 0) break;
    if (!sameAddress(from, controller_) ||
        wire::decode(buffer, static_cast<size_t>(got), n, m) != wire::DecodeStatus::kOk ||
        m.type != wire::MessageType::kState) {
      ++malformed_;
      continue;
    }
    out.push_back(ArmState{m.time, 0.0, m.seq, m.flags, m.q});
  }
  return HardwareStatus::ok();
}

HardwareStatus UdpArm::doWrite(const ArmCommand& command, double, double) {
  wire::Message m;
  m.seq = command.seq;
  m.time = command.time;
  if (command.kind == ArmCommand::Kind::kStop) {
    m.type = wire::MessageType::kStop;
    m.q = Configuration(arm().sectionCount());
  } else {
    m.type = wire::MessageType::kSetpoint;
    m.q = command.q;
  }
  uint8_t buffer[wire::messageSize(kMaxSections)];
  const size_t size = wire::encode(m, buffer);
  if (!socket_ || !socket_->sendTo(buffer, size, controller_)) {
    return HardwareStatus::error("udp send to " + controller_.toString() + ": " +
                                 std::strerror(errno));
  }
  last_seq_ = command.seq;
  return HardwareStatus::ok();
}

bool UdpArm::sendStop(uint32_t seq) {
  wire::Message m;
  m.type = wire::MessageType::kStop;
  m.seq = seq;
  m.q = Configuration(arm().sectionCount());
  uint8_t buffer[wire::messageSize(kMaxSections)];
  const size_t size = wire::encode(m, buffer);
  return socket_ && socket_->sendTo(buffer, size, controller_);
}

void UdpArm::onError(const std::string&) {
  // Whatever failed, the arm must not keep moving on a stale setpoint.
  sendStop(last_seq_ + 1);
}

}  // namespace cgrasp
