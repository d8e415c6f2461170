/// \file PixelRays.h
/// The viewing ray of every pixel of a camera, computed once per camera: lens distortion is
/// undone here (an iteration per pixel), so a frame's back-projection costs three
/// multiply-adds per pixel and no distortion model appears in the per-frame loops.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/perception/Camera.h"

namespace cgrasp::perception {

/// Undistorted normalised coordinates (x, y) of each pixel's ray (z = 1), row-major.
class PixelRays {
 public:
  explicit PixelRays(const CameraModel& camera);

  const CameraModel& camera() const { return camera_; }
  double x(size_t pixel) const { return static_cast<double>(x_[pixel]); }
  double y(size_t pixel) const { return static_cast<double>(y_[pixel]); }
  /// The base-frame point seen at `pixel` with `depth` metres along the optical axis.
  Eigen::Vector3d point(size_t pixel, double depth) const {
    return camera_.rotation * Eigen::Vector3d(depth * x(pixel), depth * y(pixel), depth) +
           camera_.translation;
  }

 private:
  CameraModel camera_;
  // float: 4e-8 relative, far below a depth camera's resolution, and half the memory traffic.
  std::vector<float> x_, y_;
};

}  // namespace cgrasp::perception
