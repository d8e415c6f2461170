/// \file Camera.h
/// The depth camera: a pinhole model with optional plumb_bob lens distortion and its pose in
/// the arm base frame (CONVENTIONS.md §1: table = x-z plane, y up), read from the YAML
/// camera file.
///
/// The camera frame is the usual optical frame: x to the image's right, y down the image,
/// z along the view. Pixel (u, v) is column u, row v, and its centre sits at (u, v), so a
/// 640x480 camera centred on its axis has cx = 319.5, cy = 239.5.
///
/// Camera file (unknown keys are errors):
/// \code{.yaml}
/// width: 640
/// height: 480
/// intrinsics: {fx: 525.0, fy: 525.0, cx: 319.5, cy: 239.5}   # pixels
/// extrinsics:                        # camera pose in the arm base frame
///   translation: [0.0, 1.2, 0.7]     # optical centre, m
///   rotation: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]   # columns: camera x, y, z axes
///   # or instead of rotation: look_at: {target: [x, y, z], up: [x, y, z]}
/// depth_scale: 0.001                 # metres per unit of a 16-bit depth image
/// depth_range: [0.4, 4.0]            # optional; readings outside are dropped
/// \endcode
/// Instead of `intrinsics`, `intrinsics_file: camera_info.yaml` (relative to the camera
/// file) takes fx, fy, cx, cy and the lens distortion from a ROS camera_info file; width
/// and height may then be left out, and must agree with it when given.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "cgrasp/perception/LensDistortion.h"

namespace cgrasp::perception {

/// Pinhole intrinsics in pixels.
struct PinholeIntrinsics {
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
};

/// A calibrated depth camera.
struct CameraModel {
  int width = 640;
  int height = 480;
  PinholeIntrinsics intrinsics;
  /// Lens distortion of the depth image (zero: ideal pinhole).
  PlumbBob distortion;
  /// Camera axes in the base frame (columns x, y, z): p_base = rotation * p_cam + translation.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// Optical centre in the base frame, m.
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  /// Metres per unit of a 16-bit depth image (the Kinect's raw stream is in mm).
  double depth_scale = 0.001;
  /// Readings outside [min_depth, max_depth] are treated as no reading.
  double min_depth = 0.0;
  double max_depth = std::numeric_limits<double>::infinity();
  /// Names the camera in messages (the file path).
  std::string source = "camera";

  /// The direction through pixel (u, v) in the camera frame, scaled to unit depth (z = 1),
  /// so depth * ray is the point; lens distortion is undone.
  Eigen::Vector3d rayInCamera(double u, double v) const {
    const Eigen::Vector2d q((u - intrinsics.cx) / intrinsics.fx,
                            (v - intrinsics.cy) / intrinsics.fy);
    const Eigen::Vector2d p = distortion.isZero() ? q : distortion.undistort(q);
    return {p.x(), p.y(), 1.0};
  }
  /// The base-frame point seen at pixel (u, v) with the given depth (m along the axis).
  Eigen::Vector3d backProject(double u, double v, double depth) const {
    return rotation * (depth * rayInCamera(u, v)) + translation;
  }
  /// Pixel coordinates (through the lens distortion) and depth of a base-frame point; false
  /// when it is behind the camera.
  bool project(const Eigen::Vector3d& p_base, double* u, double* v, double* depth) const;
};

/// The rotation of a camera at `eye` looking at `target` whose image top points along `up`
/// (as far as it can: `up` is made orthogonal to the view). Throws InputError when `up` is
/// parallel to the view or eye == target.
Eigen::Matrix3d lookAtRotation(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                               const Eigen::Vector3d& up);

/// Reads a camera file (an `intrinsics_file` is resolved against its folder). Throws
/// InputError "<file>: <key>: <problem>".
CameraModel loadCamera(const std::string& path);
/// Parses camera YAML; `source` names the text in messages, `folder` is where a relative
/// `intrinsics_file` is looked up.
CameraModel parseCamera(const std::string& yaml_text, const std::string& source,
                        const std::string& folder = ".");
/// Checks a camera built in code as the parser does (positive size and focal lengths, a
/// proper rotation, positive depth scale, a sensible depth range). Throws InputError.
void validateCamera(const CameraModel& camera);

}  // namespace cgrasp::perception
