/// \file PhysicsGraspExecutor.h
/// The physics back end of the whole operation: the execution stage (GraspExecutor.h) as
/// `cgrasp simulate` runs it, reach, wait and lift in MuJoCo (GraspSimulation.h), so that
/// `cgrasp run --physics` can say whether the object was lifted and held.
#pragma once

#include "cgrasp/hw/GraspExecutor.h"
#include "cgrasp/physics/GraspSimulation.h"

namespace cgrasp {

class PhysicsGraspExecutor : public GraspExecutor {
 public:
  explicit PhysicsGraspExecutor(SimulationOptions options = {}) : options_(options) {}
  /// Simulates the sequence along `trajectory`, waiting `delay` before the lift.
  ExecutionReport execute(const Scene& scene, const std::vector<Configuration>& path,
                          const Trajectory& trajectory, double delay) override;
  /// The whole simulation of the last execute().
  const SimulationResult& simulation() const { return last_; }

 private:
  SimulationOptions options_;
  SimulationResult last_;
};

}  // namespace cgrasp
