/// \file CameraInfo.h
/// A ROS `camera_info` YAML file as camera_calibration_parsers writes it (image_width,
/// image_height, camera_name, camera_matrix, distortion_model, distortion_coefficients,
/// rectification_matrix, projection_matrix; each matrix as {rows, cols, data}), read for a
/// depth camera's intrinsics: the camera matrix K and the plumb_bob distortion. The cgrasp
/// camera file refers to one with `intrinsics_file:` (see Camera.h); the pose always comes
/// from the cgrasp camera file, since camera_info has none.
#pragma once

#include <string>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/LensDistortion.h"

namespace cgrasp::perception {

/// What a camera_info file says about the depth image.
struct CameraInfo {
  std::string name;  ///< camera_name (may be empty)
  int width = 0;
  int height = 0;
  PinholeIntrinsics intrinsics;  ///< from camera_matrix [fx 0 cx; 0 fy cy; 0 0 1]
  PlumbBob distortion;           ///< zero when distortion_coefficients is absent or all 0
};

/// Reads a camera_info file. Unknown keys, a distortion model other than plumb_bob (or
/// "none"/empty with no coefficients), a camera matrix that is not [fx 0 cx; 0 fy cy; 0 0 1]
/// (skew is not supported), a rectification that is not the identity (a stereo pair's) and
/// non-finite numbers are InputErrors "<file>: <key>: <problem>".
CameraInfo loadCameraInfo(const std::string& path);
CameraInfo parseCameraInfo(const std::string& yaml_text, const std::string& source);

}  // namespace cgrasp::perception
