/// \file Stopwatch.h
/// Seconds since a start, on the steady clock: how every stage time in cgrasp's reports
/// (the paper's Table II) is taken.
#pragma once

#include <chrono>

namespace cgrasp {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  /// Seconds since construction or the last restart().
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace cgrasp
