#include "cgrasp/physics/GraspSimulation.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/hw/TrajectoryCheck.h"
#include "cgrasp/physics/MujocoArm.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTouchForce = 1e-3;  // N: a contact pressing less than this is not a touch

/// What the step observer accumulates.
class ContactMonitor {
 public:
  ContactMonitor(MujocoModel& model, int target) : model_(model), target_(target) {}

  void onStep() {
    const mjModel* m = model_.model();
    mjData* d = model_.data();
    double grip = 0.0;
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      int object = -1;
      if (model_.sectionOfGeom(con.geom1) >= 0) object = model_.objectOfGeom(con.geom2);
      if (model_.sectionOfGeom(con.geom2) >= 0) object = model_.objectOfGeom(con.geom1);
      if (object < 0) continue;
      mjtNum force[6];
      mj_contactForce(m, d, c, force);
      if (force[0] < kTouchForce) continue;
      if (object == target_) {
        grip += force[0];
      } else {
        touched_.insert(object);
      }
    }
    grip_ = grip;
    max_grip_ = std::max(max_grip_, grip);
    const Eigen::Matrix3d r = model_.objectRotation(target_);
    max_tilt_ = std::max(max_tilt_, std::acos(std::clamp(r(1, 2), -1.0, 1.0)));
  }

  double grip() const { return grip_; }
  double maxGrip() const { return max_grip_; }
  double maxTilt() const { return max_tilt_; }
  const std::set<int>& touched() const { return touched_; }

 private:
  MujocoModel& model_;
  int target_;
  double grip_ = 0.0, max_grip_ = 0.0, max_tilt_ = 0.0;
  std::set<int> touched_;
};

SimulationSnapshot snapshot(MujocoModel& model, size_t objects, const std::string& label) {
  SimulationSnapshot s;
  s.label = label;
  s.time = model.time();
  s.arm = model.armVertices();
  for (size_t i = 0; i < objects; ++i) {
    s.object_positions.push_back(model.objectPosition(static_cast<int>(i)));
    s.object_rotations.push_back(model.objectRotation(static_cast<int>(i)));
  }
  return s;
}

}  // namespace

void validateSimulationOptions(const SimulationOptions& o) {
  const auto check = requireOption;
  check(o.delay, o.delay >= 0.0, "--delay", "must be a number >= 0");
  check(o.lift, o.lift >= 0.0 && o.lift <= 0.5, "--lift", "must be in [0, 0.5] m");
  check(o.lift_duration, o.lift_duration > 0.0, "lift duration", "must be positive");
  check(o.hold, o.hold >= 0.0, "hold", "must be a number >= 0");
  check(o.grip, o.grip >= 0.0 && o.grip < 0.05, "--grip", "must be in [0, 0.05) m");
  check(o.grip_force_limit, o.grip_force_limit > 0.0, "--grip-force", "must be positive");
  check(o.period, o.period > 0.0, "--period", "must be positive");
  check(o.ramp, o.ramp > 0.0, "--ramp", "must be positive");
  check(o.record_period, o.record_period > 0.0, "record period", "must be positive");
  validatePhysicsOptions(o.physics);
}

Configuration closedGrip(const Arm& arm, const Configuration& grasp, double grip) {
  Configuration q = grasp;
  const int d = q.sections() - 1;
  const double k = q.kappa[d];
  // Radius 1/|k| less grip, same sense of turn: k / (1 - |k| grip); never a full turn.
  const double closed = k / std::max(1.0 - std::abs(k) * grip, 0.5);
  q.kappa[d] = std::clamp(closed, arm.section(d).kappa.min, arm.section(d).kappa.max);
  return q;
}

SimulationResult simulateGrasp(const Scene& scene, const std::vector<Configuration>& path,
                               const SimulationOptions& options) {
  validateSimulationOptions(options);
  if (path.empty()) throw InputError("path: no configurations");
  const Trajectory trajectory =
      TimeParameterizer(scene.arm, options.ramp, options.follower.tracking_limit)
          .parameterize(path, options.period);
  return simulateGrasp(scene, path, trajectory, options);
}

SimulationResult simulateGrasp(const Scene& scene, const std::vector<Configuration>& path,
                               const Trajectory& trajectory, const SimulationOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  validateSimulationOptions(options);
  if (path.empty()) throw InputError("path: no configurations");
  const int target = scene.targetIndex();
  if (target < 0)
    throw InputError(scene.source + ": target: no object has id '" + scene.target + "'");
  checkTrajectory(scene.arm, path, trajectory);

  MujocoModel model(scene, path, options.physics);
  MujocoArm arm(scene.arm, model);
  ContactMonitor monitor(model, target);

  SimulationResult result;
  const size_t objects = scene.objects.size();
  const Eigen::Vector3d start_position = model.objectPosition(target);
  result.snapshots.push_back(snapshot(model, objects, "start"));

  // Relative motion is measured in the frame of the wrapping section's middle link.
  const int n = model.linksPerSection();
  const int wrap_link = (model.sections() - 1) * n + n / 2;
  Eigen::Vector3d lift_position = start_position, lift_relative = Eigen::Vector3d::Zero();
  bool lifting = false;
  double next_sample = 0.0;
  auto record = [&] {
    if (model.time() + 1e-9 < next_sample) return;
    next_sample = model.time() + options.record_period;
    const Eigen::Vector3d p = model.objectPosition(target);
    SimulationSample s{model.time(), model.liftHeight(), 0.0, 0.0, monitor.grip()};
    if (lifting) {
      s.rise = p.y() - lift_position.y();
      const Eigen::Vector3d rel =
          model.linkRotation(wrap_link).transpose() * (p - model.linkPosition(wrap_link));
      s.slip = (rel - lift_relative).norm();
      result.slip = std::max(result.slip, s.slip);
    }
    result.samples.push_back(s);
  };
  arm.setStepObserver([&] {
    monitor.onStep();
    record();
  });

  SimulatedClock clock;
  TrajectoryFollower follower(arm, clock, options.follower);
  result.execution = follower.follow(trajectory);
  result.snapshots.push_back(snapshot(model, objects, "grasp reached"));

  if (result.execution.reached()) {
    const double t_wait = model.time();
    // The wrap closes over the first half of the wait, and stops closing once it presses
    // the target with the grip force limit: a pneumatic section's pressure bounds its force.
    const double close_time = 0.5 * options.delay;
    const double step = 0.01;
    double closure = 0.0;
    for (double t = t_wait; t < t_wait + options.delay - 1e-9; t += step) {
      if (monitor.grip() < options.grip_force_limit && close_time > 0.0) {
        closure = std::min(options.grip, closure + options.grip * step / close_time);
      }
      arm.holdAt(closedGrip(scene.arm, path.back(), close_time > 0.0 ? closure : options.grip));
      arm.advanceTo(std::min(t + step, t_wait + options.delay));
    }
    if (options.delay <= 0.0) arm.holdAt(closedGrip(scene.arm, path.back(), options.grip));
    lift_position = model.objectPosition(target);
    lift_relative =
        model.linkRotation(wrap_link).transpose() * (lift_position - model.linkPosition(wrap_link));
    result.target_push = Eigen::Vector2d(lift_position.x() - start_position.x(),
                                         lift_position.z() - start_position.z())
                             .norm();
    result.snapshots.push_back(snapshot(model, objects, "lift begins"));
    lifting = true;
    const double t_lift = model.time();
    const double chunk = std::max(model.timestep(), 0.01);
    for (double t = t_lift; t < t_lift + options.lift_duration - 1e-9; t += chunk) {
      const double u = std::min((t + chunk - t_lift) / options.lift_duration, 1.0);
      model.setLiftTarget(options.lift * 0.5 * (1.0 - std::cos(kPi * u)));
      arm.advanceTo(t + chunk);
    }
    model.setLiftTarget(options.lift);
    const double t_hold = model.time();
    double lowest = std::numeric_limits<double>::infinity();
    for (double t = t_hold; t < t_hold + options.hold - 1e-9; t += chunk) {
      arm.advanceTo(t + chunk);
      lowest = std::min(lowest, model.objectPosition(target).y() - lift_position.y());
    }
    result.rise = model.objectPosition(target).y() - lift_position.y();
    if (!std::isfinite(lowest)) lowest = result.rise;
    result.lifted = result.rise >= 0.8 * options.lift && lowest >= 0.8 * options.lift;
    result.snapshots.push_back(snapshot(model, objects, "held"));
  }
  result.max_grip_force = monitor.maxGrip();
  result.tilt = monitor.maxTilt();
  for (int i : monitor.touched())
    result.touched.push_back(scene.objects[static_cast<size_t>(i)].id);
  result.sim_time = model.time();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace cgrasp
