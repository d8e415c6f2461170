/// \file GraspSimulation.h
/// The paper's grasp sequence in physics (Sec. VI; CONVENTIONS.md §10): the arm follows
/// the planned path, timed as `cgrasp execute` times it and streamed by the hardware
/// layer's TrajectoryFollower to a MujocoArm in simulated time; it waits, closing its
/// wrap; the stage under its base raises it by the lift height over the lift duration;
/// it holds. What happened to the target is measured throughout.
///
/// The lift is an assumption (the paper does not say how the OctArm raised the object):
/// a vertical stage under the arm's base lifts the whole arm, so the object can only rise
/// if the wrap's contacts carry its weight by friction (docs/PHYSICS.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cgrasp/hw/TrajectoryFollower.h"
#include "cgrasp/physics/MujocoModel.h"

namespace cgrasp {

struct SimulationOptions {
  double delay = 1.0;          ///< s between reaching the grasp and the lift (the paper's wait)
  double lift = 0.05;          ///< m the stage rises (the paper's 2 inches)
  double lift_duration = 2.0;  ///< s
  double hold = 1.0;           ///< s held at the top
  /// m by which the wrapping (distal) section's circle closes during the wait: the
  /// pressure a pneumatic wrap keeps up, which makes the grip. 0 holds the planned grasp.
  double grip = 0.01;
  /// N: the wrap stops closing once it presses the target this hard (the pressure limit
  /// of a pneumatic section); it closes over the first half of the wait. The force can
  /// still exceed this: the servos catch up with the closure already commanded, and a
  /// planned squeeze presses before any closing (docs/PHYSICS.md).
  double grip_force_limit = 30.0;
  double period = 0.01;         ///< s between setpoints (as `execute`)
  double ramp = 0.5;            ///< s to reach a rate limit (as `execute`)
  double record_period = 0.02;  ///< s between recorded samples
  FollowerOptions follower;
  PhysicsOptions physics;
};

/// One recorded instant.
struct SimulationSample {
  double time;        ///< s
  double stage;       ///< m: the stage's height
  double rise;        ///< m: the target's centre of mass above where it was when the lift began
  double slip;        ///< m: its motion relative to the wrapping section since the lift began
  double grip_force;  ///< N: sum of the normal forces between the arm and the target
};

/// The arm and objects at one moment, for pictures.
struct SimulationSnapshot {
  std::string label;
  double time = 0.0;
  std::vector<Eigen::Vector3d> arm;               ///< link chain vertices (scene frame)
  std::vector<Eigen::Vector3d> object_positions;  ///< every object's centre of mass
  std::vector<Eigen::Matrix3d> object_rotations;
};

struct SimulationResult {
  bool lifted = false;
  double rise = 0.0;                 ///< m, final rise of the target
  double slip = 0.0;                 ///< m, largest motion relative to the wrapping section
  double tilt = 0.0;                 ///< rad, largest tilt of the target
  double target_push = 0.0;          ///< m the target moved on the table before the lift
  double max_grip_force = 0.0;       ///< N
  std::vector<std::string> touched;  ///< ids of other objects the arm touched
  double sim_time = 0.0;             ///< simulated s
  double wall_time = 0.0;            ///< s of this call, model building included
  FollowReport execution;            ///< the follower's run along the path
  std::vector<SimulationSample> samples;
  std::vector<SimulationSnapshot> snapshots;
};

/// Checks the options; throws InputError naming the first bad one.
void validateSimulationOptions(const SimulationOptions& options);

/// Runs the sequence on `path` (its first configuration is where the arm starts, its last
/// the grasp) in `scene`. Throws InputError for bad options or a path the arm cannot
/// follow (out of range); an aborted run is a result (execution.outcome), not an error.
SimulationResult simulateGrasp(const Scene& scene, const std::vector<Configuration>& path,
                               const SimulationOptions& options = {});

/// The same along a trajectory already timed from `path` (its period and ramp then rule;
/// SimulationOptions::period and ramp are not used), checked against the arm before use.
SimulationResult simulateGrasp(const Scene& scene, const std::vector<Configuration>& path,
                               const Trajectory& trajectory, const SimulationOptions& options);

/// The grasp with its distal section's circle closed by `grip` metres (its radius less
/// grip, the curvature kept inside its range): what the wrap squeezes towards.
Configuration closedGrip(const Arm& arm, const Configuration& grasp, double grip);

}  // namespace cgrasp
