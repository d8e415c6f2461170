/// \file SignalStop.h
/// SIGINT and SIGTERM as a flag: while a SignalStop lives, either signal sets it instead
/// of killing the process, so that a command driving an arm can send STOP first.
#pragma once

#include <atomic>

namespace cgrasp::cli {

class SignalStop {
 public:
  SignalStop();
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  /// Set once a signal has arrived.
  static const std::atomic<bool>& flag();
};

}  // namespace cgrasp::cli
