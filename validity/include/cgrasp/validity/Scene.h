/// \file Scene.h
/// The planning scene of CONVENTIONS.md §6: the arm, its start, the objects on the table
/// (outlines in the x-z plane), the target to grasp, its wrap and squeeze allowance.
/// A plain data model without collision geometry, shared by goals, planners and checkers.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Defaults of the optional physical keys of CONVENTIONS.md §10.
constexpr double kDefaultObjectHeight = 0.1;    ///< m
constexpr double kDefaultObjectMass = 0.3;      ///< kg
constexpr double kDefaultObjectFriction = 0.8;  ///< Coulomb coefficient
constexpr double kDefaultTableFriction = 0.5;   ///< Coulomb coefficient

/// One object's outline on the table. Coordinates are (x, z) in metres.
struct SceneObject {
  enum class Kind { Polygon, Circle, Box };

  std::string id;
  Kind kind = Kind::Circle;
  /// Polygon vertices in the order given (either winding; non-convex allowed).
  std::vector<Eigen::Vector2d> polygon;
  /// Circle: centre and radius. Box: centre, full size (width along the box's local x,
  /// depth along its local z) and yaw, the right-handed rotation about +y: the local x axis
  /// is (cos yaw, -sin yaw) and the local z axis (sin yaw, cos yaw) in (x, z).
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  /// Physical properties (CONVENTIONS.md §10): the outline is extruded from the table up to
  /// `height` (m); `mass` in kg; `friction` the Coulomb coefficient against the arm.
  double height = kDefaultObjectHeight;
  double mass = kDefaultObjectMass;
  double friction = kDefaultObjectFriction;

  static SceneObject makePolygon(std::string id, std::vector<Eigen::Vector2d> vertices);
  static SceneObject makeCircle(std::string id, const Eigen::Vector2d& center, double radius);
  static SceneObject makeBox(std::string id, const Eigen::Vector2d& center,
                             const Eigen::Vector2d& size, double yaw);

  /// The outline's vertices, counter-clockwise (positive area x_i z_{i+1} - x_{i+1} z_i):
  /// a polygon's vertices, a box's four corners; empty for a circle (use center, radius).
  std::vector<Eigen::Vector2d> outline() const;
  /// Smallest axis-aligned box around the outline: (min x, min z), (max x, max z).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
};

/// A scene (CONVENTIONS.md §6).
struct Scene {
  Arm arm;
  Configuration start;
  double wrap = 1.0;
  double squeeze = 0.0;
  /// Coulomb coefficient between the table and every object (CONVENTIONS.md §10).
  double table_friction = kDefaultTableFriction;
  std::string target;
  std::vector<SceneObject> objects;
  /// Names the scene in messages (the file path, or a description for generated scenes).
  std::string source = "scene";

  explicit Scene(Arm a) : arm(std::move(a)), start(arm.midConfiguration()) {}

  /// Index of the object with this id, or -1.
  int objectIndex(const std::string& id) const;
  int targetIndex() const { return objectIndex(target); }
  /// The target object; throws InputError when the target id names no object.
  const SceneObject& targetObject() const;
};

/// Reads a scene file; `arm` paths are relative to the file's folder. Throws InputError
/// with a one-line "<file>: <key>: <problem>" message.
Scene loadScene(const std::string& path);

/// Parses scene YAML. `source` names the text in messages; `base_dir` resolves arm paths.
Scene parseScene(const std::string& yaml_text, const std::string& source,
                 const std::string& base_dir);

/// The scene as the YAML of CONVENTIONS.md §6 (what loadScene reads back as the same
/// scene, to 10 significant digits). `arm_ref` is what the `arm:` key says: a built-in name
/// or a path (relative to the scene file). `comment`, if not empty, opens the text as a
/// comment line. The one scene writer: `cgrasp generate`, `cgrasp detect --scene-out`.
std::string sceneToYaml(const Scene& scene, const std::string& arm_ref,
                        const std::string& comment = "");
/// Writes sceneToYaml to `path`; throws InputError when it cannot.
void writeSceneFile(const std::string& path, const Scene& scene, const std::string& arm_ref,
                    const std::string& comment = "");

/// Checks everything the contract requires of a scene, whether parsed or built in code:
/// ids unique and non-empty, target present, polygons of >= 3 vertices that are simple and
/// of non-zero area, finite numbers, positive radii, sizes, heights and masses, frictions
/// >= 0, wrap in (0, 2], squeeze in [0, smallest tube radius), start with one value per section
/// inside the arm's limits. Throws InputError "<scene.source>: <key>: <problem>".
void validateScene(const Scene& scene);

/// The polygon rules of validateScene alone (>= 3 finite vertices, simple, non-zero area),
/// for outlines given elsewhere (the command line). Throws InputError "<name>: <problem>".
void validatePolygon(const std::vector<Eigen::Vector2d>& vertices, const std::string& name);

/// The squeeze rule of validateScene alone (finite, >= 0, less than the arm's smallest tube
/// radius, or the backbone itself would enter the target). Throws InputError
/// "<name>: <problem>".
void validateSqueeze(double squeeze, const Arm& arm, const std::string& name);

}  // namespace cgrasp
