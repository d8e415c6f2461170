/// \file CountingChecker.h
/// A collision checker that counts the queries it forwards: how benchmarks report
/// "collision checks" per run, whoever asks (validity checker, motion validator, goal).
#pragma once

#include <atomic>
#include <cstdint>

#include "cgrasp/validity/CollisionChecker.h"

namespace cgrasp {

class CountingChecker : public CollisionChecker {
 public:
  explicit CountingChecker(CollisionCheckerPtr inner);

  bool collides(const Configuration& q) const override;
  Margins margins(const Configuration& q) const override;
  Margins cappedMargins(const Configuration& q, const Margins& cap) const override;
  void evaluate(const Configuration& q, Evaluation* out) const override;
  double targetForgiveness() const override { return inner_->targetForgiveness(); }
  std::string name() const override { return inner_->name(); }

  /// Queries since construction or the last reset (collides, margins, capped margins and
  /// evaluate).
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  void reset() { count_.store(0, std::memory_order_relaxed); }

 private:
  CollisionCheckerPtr inner_;
  mutable std::atomic<std::uint64_t> count_{0};
};

}  // namespace cgrasp
