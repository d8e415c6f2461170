/// \file SceneScript.h
/// A scene whose objects move on a script: the scripted test scenes of replanning from
/// new frames (docs/RUN.md, "Replanning"). An obstacle slides into the arm's path; a
/// target is pushed aside, as the paper saw its target move after the first contact.
/// The renderer turns a script into the camera's frame sequence (`cgrasp render-depth
/// --script`), and at(t) is the ground truth against which what the arm did is judged.
///
/// \code{.yaml}
///   scene: op3_grasp_avoid.yaml   # relative to this file
///   period: 0.25                  # s between frames
///   duration: 16                  # s of frames (frames at 0, period, ..., duration)
///   moves:                        # straight slides at constant speed
///     - {object: can, start: 2.0, end: 4.0, by: [0.0, -0.12]}
/// \endcode
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "cgrasp/validity/Scene.h"

namespace cgrasp::perception {

/// One object sliding by `by` (m, in x-z) at constant speed from `start` to `end` (s).
struct ObjectMove {
  std::string object;
  double start = 0.0;
  double end = 0.0;
  Eigen::Vector2d by = Eigen::Vector2d::Zero();
};

struct SceneScript {
  explicit SceneScript(Scene s) : scene(std::move(s)) {}
  Scene scene;  ///< the objects where they stand at time 0
  double period = 0.25;
  double duration = 10.0;
  std::vector<ObjectMove> moves;
  std::string source = "script";

  /// The scene at time t (s): every move's share of its slide done by then.
  Scene at(double t) const;
  /// How many frames: at 0, period, ..., up to duration.
  int frameCount() const;
};

/// The object moved rigidly by `offset` (m).
SceneObject translated(const SceneObject& object, const Eigen::Vector2d& offset);

/// Reads a script file; its `scene` path is relative to the file's folder. Throws
/// InputError "<file>: <key>: <problem>".
SceneScript loadSceneScript(const std::string& path);

}  // namespace cgrasp::perception
