// The arm in the camera's view: drawing it and masking it use one geometry, and what
// is masked is exactly the tube grown by the margin (checked point by point against the
// distance to the backbone, an independent computation).
#include <catch2/catch.hpp>

#include "cgrasp/kinematics/ArmFile.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/perception/ArmMask.h"
#include "cgrasp/perception/DepthRenderer.h"

using namespace cgrasp;
using namespace cgrasp::perception;

namespace {
CameraModel overheadCamera() {
  return loadCamera(std::string(CGRASP_SOURCE_DIR) + "/data/cameras/kinect_overhead.yaml");
}

/// Distance (m) from a base-frame point to the arm's tube axis (backbone lifted r_i),
/// less the tube radius: <= 0 inside the body. Brute force over a fine backbone.
double bodyDistance(const Arm& arm, const Configuration& q, const Eigen::Vector3d& p) {
  double best = 1e9;
  for (int i = 0; i < q.sections(); ++i) {
    const double r = arm.section(i).radius;
    for (int k = 0; k <= 400; ++k) {
      const Eigen::Vector2d b = planarPointOnSection(q, i, q.length[i] * k / 400).point;
      best = std::min(best, (p - Eigen::Vector3d(b.x(), r, b.y())).norm() - r);
    }
  }
  return best;
}
}  // namespace

TEST_CASE("drawn into an empty table, the arm is exactly what the mask removes") {
  const CameraModel camera = overheadCamera();
  const Arm arm = loadArm("octarm");
  const Configuration q({-1.8, 3.3, -4.0}, {0.30, 0.28, 0.35});
  const DepthImage table = renderDepth(camera, {});
  DepthImage with_arm = table;
  drawArm(with_arm, camera, arm, q);
  int arm_pixels = 0;
  for (size_t k = 0; k < table.depth.size(); ++k)
    arm_pixels += with_arm.depth[k] < table.depth[k] - 1e-9;
  REQUIRE(arm_pixels > 2000);  // about 0.1 m^2 of tubes seen from 1.2 m
  // Every drawn point lies on the body's surface.
  for (int v = 0; v < camera.height; v += 7) {
    for (int u = 0; u < camera.width; u += 7) {
      if (!(with_arm.at(u, v) < table.at(u, v) - 1e-9)) continue;
      const Eigen::Vector3d p = camera.backProject(u, v, with_arm.at(u, v));
      REQUIRE(std::abs(bodyDistance(arm, q, p)) < 2e-3);
    }
  }
  DepthImage masked = with_arm;
  const int removed = maskArm(masked, camera, arm, q, 0.01);
  REQUIRE(removed >= arm_pixels);
  for (int v = 0; v < camera.height; v += 3) {
    for (int u = 0; u < camera.width; u += 3) {
      const double z = with_arm.at(u, v);
      const double distance = bodyDistance(arm, q, camera.backProject(u, v, z));
      INFO("pixel " << u << ", " << v << " at " << distance << " m from the body");
      if (distance < 0.0099) REQUIRE(masked.at(u, v) == 0.0);  // inside the grown body
      if (distance > 0.0101) REQUIRE(masked.at(u, v) == z);    // outside it: kept
    }
  }
}

TEST_CASE("the arm mask rejects a negative margin and a frame of the wrong size") {
  const CameraModel camera = overheadCamera();
  const Arm arm = loadArm("octarm");
  DepthImage depth(camera.width, camera.height);
  REQUIRE_THROWS(maskArm(depth, camera, arm, arm.midConfiguration(), -0.01));
  DepthImage small(10, 10);
  REQUIRE_THROWS(maskArm(small, camera, arm, arm.midConfiguration(), 0.01));
}
