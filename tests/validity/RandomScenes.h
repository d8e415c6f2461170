/// \file RandomScenes.h
/// Random OctArm scenes and configurations for the validity tests: two circles, two boxes
/// and one (often non-convex) polygon scattered over the arm's reach.
#pragma once

#include <cmath>
#include <random>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::test {

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// A random configuration inside the arm's ranges; now and then a section is straight or
/// nearly so (when its range allows), the case that breaks careless formulas.
inline Configuration randomConfiguration(const Arm& arm, std::mt19937& rng) {
  Configuration q(arm.sectionCount());
  for (int i = 0; i < arm.sectionCount(); ++i) {
    const SectionSpec& s = arm.section(i);
    q.kappa[i] = uniform(rng, s.kappa.min, s.kappa.max);
    const double roll = uniform(rng, 0.0, 1.0);
    if (roll < 0.05 && s.kappa.contains(0.0)) q.kappa[i] = 0.0;
    if (roll > 0.97 && s.kappa.contains(1e-9)) q.kappa[i] = 1e-9;
    q.length[i] = uniform(rng, s.length.min, s.length.max);
  }
  return q;
}

/// A star-shaped polygon of n vertices around c, radii in [rmin, rmax] (non-convex when
/// the radii differ enough).
inline std::vector<Eigen::Vector2d> randomStar(std::mt19937& rng, const Eigen::Vector2d& c, int n,
                                               double rmin, double rmax) {
  std::vector<Eigen::Vector2d> p;
  const double phase = uniform(rng, 0.0, 6.283185307179586);
  for (int k = 0; k < n; ++k) {
    const double a = phase + 6.283185307179586 * k / n;
    const double r = uniform(rng, rmin, rmax);
    p.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  if (uniform(rng, 0.0, 1.0) < 0.5) std::reverse(p.begin(), p.end());  // either winding
  return p;
}

inline Eigen::Vector2d randomPlace(std::mt19937& rng) {
  return {uniform(rng, -0.9, 0.9), uniform(rng, 0.1, 1.3)};
}

/// An arm that curls far enough for its first and third sections to meet (the OctArm
/// rarely can), so that self-collision gets exercised.
inline Arm curlyArm() {
  std::vector<SectionSpec> sections(3);
  const double radii[3] = {0.04, 0.03, 0.02};
  for (int i = 0; i < 3; ++i) {
    sections[static_cast<size_t>(i)].kappa = {-12.0, 12.0};
    sections[static_cast<size_t>(i)].length = {0.2, 0.5};
    sections[static_cast<size_t>(i)].radius = radii[i];
  }
  return Arm("curly", sections);
}

/// Two circles, two boxes, one polygon; a random one is the target; squeeze 0 or 1 cm.
/// One scene in four uses the curly arm instead of the OctArm.
inline Scene randomScene(std::mt19937& rng, const std::string& name = "random scene") {
  Scene scene(rng() % 4 == 0 ? curlyArm() : loadArm("octarm"));
  scene.source = name;
  scene.start = scene.arm.midConfiguration();
  for (int k = 0; k < 2; ++k) {
    scene.objects.push_back(SceneObject::makeCircle("circle" + std::to_string(k), randomPlace(rng),
                                                    uniform(rng, 0.01, 0.12)));
  }
  for (int k = 0; k < 2; ++k) {
    scene.objects.push_back(SceneObject::makeBox(
        "box" + std::to_string(k), randomPlace(rng),
        {uniform(rng, 0.01, 0.25), uniform(rng, 0.01, 0.25)}, uniform(rng, -3.2, 3.2)));
  }
  scene.objects.push_back(
      SceneObject::makePolygon("polygon", randomStar(rng, randomPlace(rng), 7, 0.03, 0.15)));
  scene.target = scene.objects[static_cast<size_t>(rng() % scene.objects.size())].id;
  scene.squeeze = (rng() % 2) ? 0.0 : 0.01;
  validateScene(scene);
  return scene;
}

}  // namespace cgrasp::test
