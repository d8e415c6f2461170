/// \file MujocoArm.h
/// The physics arm behind the hardware layer's ArmInterface: the same TrajectoryFollower
/// that drives the real OctArm over §8 drives the MuJoCo model, in simulated time.
///
/// It behaves as §8's controller does: the SetpointGate's rules (accepted, ignored,
/// REJECTED, the watchdog hold), each section's dead time before a setpoint reaches its
/// servos, and the servos' pneumatic lag in the model itself. read(time) steps the physics
/// up to `time` and reports one STATE with the configuration the link chain stands for.
/// A hold (STOP, or the watchdog) keeps the last setpoint: a pneumatic arm holds by
/// keeping its pressures.
#pragma once

#include <deque>
#include <functional>

#include "cgrasp/hw/ArmInterface.h"
#include "cgrasp/hw/SetpointGate.h"
#include "cgrasp/physics/MujocoModel.h"

namespace cgrasp {

class MujocoArm : public ArmInterface {
 public:
  /// The model must outlive the arm; its current state is the arm's start.
  MujocoArm(const Arm& arm, MujocoModel& model, GateOptions options = {});

  /// Steps the physics until its clock reaches `time` (s), applying setpoints whose dead
  /// time has passed and calling the step observer after every step.
  void advanceTo(double time);
  /// Holds `q` directly, past the gate: for the grip and lift that follow a trajectory.
  void holdAt(const Configuration& q);
  /// Called after every physics step (recording, contact monitoring).
  void setStepObserver(std::function<void()> observer) { observer_ = std::move(observer); }
  MujocoModel& model() { return model_; }

 protected:
  HardwareStatus doRead(double time, double period, std::vector<ArmState>& out) override;
  HardwareStatus doWrite(const ArmCommand& command, double time, double period) override;

 private:
  struct Pending {
    double due;
    Configuration q;
  };
  MujocoModel& model_;
  SetpointGate gate_;
  std::deque<Pending> pending_;
  double dead_time_ = 0.0;
  std::function<void()> observer_;
};

}  // namespace cgrasp
