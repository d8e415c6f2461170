#include "cgrasp/perception/ArmMask.h"

#include <algorithm>
#include <cmath>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::perception {

namespace {

constexpr double kSpacing = 0.005;

/// Calls visit(centre, reach, u0, u1, v0, v1) for every sphere of the arm's body grown by
/// `margin`, with the pixel window its image lies in.
template <class Visit>
void forEachBodySphere(const DepthImage& depth, const CameraModel& camera, const Arm& arm,
                       const Configuration& q, double margin, Visit visit) {
  for (int i = 0; i < q.sections(); ++i) {
    const double r = arm.section(i).radius;
    const double reach = r + margin;
    const int samples = std::max(1, static_cast<int>(std::ceil(q.length[i] / kSpacing)));
    for (int k = 0; k <= samples; ++k) {
      const Eigen::Vector2d b = planarPointOnSection(q, i, q.length[i] * k / samples).point;
      const Eigen::Vector3d centre(b.x(), r, b.y());
      double u = 0.0, v = 0.0, d = 0.0;
      if (!camera.project(centre, &u, &v, &d) || d <= reach) continue;
      // The sphere's image lies within this many pixels of its centre's (a cone's
      // half-angle asin(R / d) < R / (d - R), with 2 pixels of slack).
      const double f = std::max(camera.intrinsics.fx, camera.intrinsics.fy);
      const double pixels = f * reach / (d - reach) + 2.0;
      const int u0 = std::max(0, static_cast<int>(std::floor(u - pixels)));
      const int u1 = std::min(depth.width - 1, static_cast<int>(std::ceil(u + pixels)));
      const int v0 = std::max(0, static_cast<int>(std::floor(v - pixels)));
      const int v1 = std::min(depth.height - 1, static_cast<int>(std::ceil(v + pixels)));
      visit(centre, reach, u0, u1, v0, v1);
    }
  }
}

void requireCameraSize(const DepthImage& depth, const CameraModel& camera) {
  if (depth.width != camera.width || depth.height != camera.height) {
    throw InputError("arm mask: the depth image is not the camera's size");
  }
}

}  // namespace

void drawArm(DepthImage& depth, const CameraModel& camera, const Arm& arm, const Configuration& q) {
  requireCameraSize(depth, camera);
  const Eigen::Vector3d origin = camera.translation;
  forEachBodySphere(depth, camera, arm, q, 0.0,
                    [&](const Eigen::Vector3d& c, double r, int u0, int u1, int v0, int v1) {
                      for (int y = v0; y <= v1; ++y) {
                        for (int x = u0; x <= u1; ++x) {
                          // The ray's direction has unit depth, so its parameter is the depth.
                          const Eigen::Vector3d dir = camera.rotation * camera.rayInCamera(x, y);
                          const Eigen::Vector3d oc = c - origin;
                          const double a = dir.squaredNorm(), b = dir.dot(oc);
                          const double disc = b * b - a * (oc.squaredNorm() - r * r);
                          if (disc < 0.0) continue;
                          const double t = (b - std::sqrt(disc)) / a;
                          double& z = depth.at(x, y);
                          if (t > 0.0 && (!(z > 0.0) || t < z)) z = t;
                        }
                      }
                    });
}

int maskArm(DepthImage& depth, const CameraModel& camera, const Arm& arm, const Configuration& q,
            double margin) {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw InputError("arm mask margin: must be a number >= 0");
  }
  requireCameraSize(depth, camera);
  int removed = 0;
  forEachBodySphere(depth, camera, arm, q, margin,
                    [&](const Eigen::Vector3d& c, double reach, int u0, int u1, int v0, int v1) {
                      for (int y = v0; y <= v1; ++y) {
                        for (int x = u0; x <= u1; ++x) {
                          double& z = depth.at(x, y);
                          if (!(z > 0.0)) continue;
                          if ((camera.backProject(x, y, z) - c).squaredNorm() <= reach * reach) {
                            z = 0.0;
                            ++removed;
                          }
                        }
                      }
                    });
  return removed;
}

}  // namespace cgrasp::perception
