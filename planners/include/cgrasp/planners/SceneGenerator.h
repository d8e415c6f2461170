/// \file SceneGenerator.h
/// Reproducible clutter suites for benchmarking: random tabletop scenes that are
/// feasible by construction.
///
/// Each scene gets a polygonal target placed where the arm has grasping configurations,
/// a random valid start, and a witness path to one of the target's free grasps: the
/// straight motion, or two motions through a random via configuration. Obstacles
/// (circles, boxes, convex polygons) are then dropped one at a time, half of them on the
/// sweep of the straight motion so that the direct grasp is often blocked, and each is
/// kept only if the witness stays certified valid. The witness ships with the scene, so
/// anyone can check that a solution exists.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

struct SceneGeneratorOptions {
  std::uint64_t seed = 1;
  int min_obstacles = 1;
  int max_obstacles = 4;
  double wrap = 0.5;
  /// Target outlines: the minimum enclosing circle's radius range, metres.
  double min_target_radius = 0.10;
  double max_target_radius = 0.22;
  /// Obstacle size range (radius, or half the larger side), metres.
  double min_obstacle_size = 0.03;
  double max_obstacle_size = 0.07;
};

struct GeneratedScene {
  Scene scene;
  std::vector<Configuration> witness;  ///< a certified valid path to a free grasp
};

/// `count` scenes; scene k depends only on (seed, k). Throws InputError for bad options.
std::vector<GeneratedScene> generateScenes(const Arm& arm, int count,
                                           const SceneGeneratorOptions& options);

}  // namespace cgrasp
