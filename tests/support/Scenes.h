// Scenes that several test programs build the same way.
#pragma once

#include <cmath>
#include <string>

#include "cgrasp/planners/GraspProblem.h"

namespace cgrasp::test {

/// The scene with 16 posts on its target's grasp circle (enclosing circle grown by the
/// tip's tube radius): they cut every section-3 wrap, yet leave the target untouched.
inline Scene walledScene(Scene scene) {
  const int tip = scene.arm.sectionCount() - 1;
  const ObjectCircle c =
      graspCircles(scene.targetObject(), scene.arm.section(tip).radius).enclosing;
  for (int k = 0; k < 16; ++k) {
    const double a = 2.0 * M_PI * k / 16;
    scene.objects.push_back(SceneObject::makeCircle(
        "post" + std::to_string(k),
        c.center + (c.radius + 0.02) * Eigen::Vector2d(std::cos(a), std::sin(a)), 0.03));
  }
  return scene;
}

}  // namespace cgrasp::test
