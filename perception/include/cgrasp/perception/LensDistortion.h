/// \file LensDistortion.h
/// The plumb_bob lens model of ROS camera_info and OpenCV (Brown-Conrady: radial k1 k2 k3,
/// tangential p1 p2), acting on normalised image coordinates (x, y) = ((u-cx)/fx, (v-cy)/fy).
/// A depth camera's pixel sees the ray through the *undistorted* point, so back-projection
/// needs the inverse, which has no closed form: undistort() iterates to 1e-12.
#pragma once

#include <Eigen/Core>

namespace cgrasp::perception {

/// plumb_bob coefficients; all zero is the ideal pinhole.
struct PlumbBob {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

  bool isZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
  /// Where the lens images the ideal normalised point p.
  Eigen::Vector2d distort(const Eigen::Vector2d& p) const;
  /// The ideal normalised point the lens images at q (the inverse of distort), by
  /// fixed-point iteration as OpenCV's undistortPoints, refined by Newton steps; exact to
  /// about 1e-12 for the distortions real lenses have (|correction| well below the radius).
  Eigen::Vector2d undistort(const Eigen::Vector2d& q) const;
};

}  // namespace cgrasp::perception
