/// \file MujocoModel.h
/// The grasp scene as a MuJoCo 2.2 model (Todorov, Erez and Tassa, "MuJoCo: a physics
/// engine for model-based control", IROS 2012): the arm as a chain of rigid capsule links
/// (LinkChain.h) whose servos hold the commanded configuration through a pneumatic lag, on
/// a vertical stage that lifts the whole arm; the table; every object its outline extruded
/// to its height, free to move.
///
/// Frames: MuJoCo's z is up, so the scene's (x, y up, z) is MuJoCo's (x, -z, y). Every
/// position this class returns is in the scene's frame. The servo of each joint is
/// `kp (act - q)` with `act` following the setpoint through the section's time constant;
/// kp comes from the section's bending stiffness (hinges: EI / link length) or the axial
/// stiffness (slides: EA / link length), armature and damping give every servo the same
/// natural period, so that one time step keeps all of them stable (docs/PHYSICS.md).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "cgrasp/physics/LinkChain.h"
#include "cgrasp/validity/Scene.h"

struct mjModel_;
struct mjData_;

namespace cgrasp {

/// Modelling choices that are not properties of the arm or the scene.
struct PhysicsOptions {
  int links_per_section = 10;     ///< rigid links per section (>= 2)
  double timestep = 0.005;        ///< s
  double axial_stiffness = 2000;  ///< N: EA of every section (its length servo)
  double servo_period = 0.05;     ///< s: natural period given to every joint servo
  double lift_stiffness = 20000;  ///< N/m: the stage's position servo
  double arm_friction = 0.0;      ///< the arm's own coefficient (the object's rules, §10)
  int noslip_iterations = 10;     ///< MuJoCo's no-slip solver passes
  double impratio = 10.0;         ///< ratio of frictional to normal constraint impedance
  /// s: MuJoCo's contact time constant (solref) of objects and table, MuJoCo's default
  /// (at least two time steps). 10 ms sank less under strong grips but changed no
  /// verdict of the agreement suite for the better (docs/BENCHMARKS.md).
  double contact_time_constant = 0.02;
};

/// Checks the options; throws InputError naming the first bad one.
void validatePhysicsOptions(const PhysicsOptions& options);

/// The MJCF text of the scene. Each link of section i is a capsule `link_lengths[i]` long
/// (at most its shortest chord along the motion, so that no link reaches past the next
/// joint; between links the capsules' round ends cover the gap, docs/PHYSICS.md).
std::string mujocoSceneXml(const Scene& scene, const std::vector<double>& link_lengths,
                           const PhysicsOptions& options = {});

/// A compiled model and its state. Not copyable; one thread at a time.
class MujocoModel {
 public:
  /// Builds and compiles the model for an arm that will move along `path` (its links
  /// sized by shortestChords); the arm rests at the path's start, its servos holding it.
  /// Throws InputError when MuJoCo refuses the model (its message included).
  MujocoModel(const Scene& scene, const std::vector<Configuration>& path,
              const PhysicsOptions& options = {});
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const mjModel_* model() const { return model_; }
  mjData_* data() { return data_; }
  const mjData_* data() const { return data_; }
  const std::string& xml() const { return xml_; }
  int sections() const { return sections_; }
  int linksPerSection() const { return links_; }
  double timestep() const;
  double time() const;
  /// One physics step.
  void step();

  /// Servo setpoints of the arm's joints (the actuators' ctrl).
  void setArmTarget(const Configuration& q);
  /// The arm's current joint values, and the configuration they stand for.
  LinkChainPose armChain() const;
  Configuration armConfiguration() const;
  /// The stage's setpoint and its height (m above its start).
  void setLiftTarget(double height);
  double liftHeight() const;

  /// Scene-frame position of the end of every link, base first (as chainVertices).
  std::vector<Eigen::Vector3d> armVertices() const;
  /// Section index of an arm geom, -1 for any other geom.
  int sectionOfGeom(int geom) const;
  /// Object index (scene order) of an object geom, -1 for any other geom.
  int objectOfGeom(int geom) const;
  /// Scene-frame centre of mass and rotation (columns: the body's axes, the third its up
  /// at the start) of object i.
  Eigen::Vector3d objectPosition(int object) const;
  Eigen::Matrix3d objectRotation(int object) const;
  /// Scene-frame pose of link k's body.
  Eigen::Vector3d linkPosition(int link) const;
  Eigen::Matrix3d linkRotation(int link) const;

 private:
  std::string xml_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  int sections_ = 0, links_ = 0;
  std::vector<int> hinge_qpos_, slide_qpos_;  // per link k: qpos of its hinge, of its chord
  std::vector<int> hinge_act_, slide_act_;    // actuator ids
  int lift_qpos_ = -1, lift_act_ = -1;
  std::vector<int> link_body_, object_body_;
  std::vector<int> geom_section_, geom_object_;  // per geom
};

/// Scene frame (x, y up, z) from MuJoCo's (x, y, z up), and back.
inline Eigen::Vector3d sceneFromMujoco(const double* p) {
  return {p[0], p[2], -p[1]};
}

}  // namespace cgrasp
