/// \file DetectionOverlay.h
/// A picture of what the detector found, for a person to check at a glance: the depth frame
/// in false colour (near red to far blue, no reading black, table pixels dimmed) with each
/// object's outline, its minimum enclosing circle and its id drawn on it, all projected back
/// into the image through the camera (lens distortion included) from the table plane.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/perception/ObjectDetector.h"

namespace cgrasp::perception {

/// A circle on the table, (x, z) centre and radius, m.
struct TableCircle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};

/// Draws the overlay. `circles` (one per object of `result`, same order; may be empty) are
/// drawn dashed; outlines solid. Truncated objects are labelled "<id> cut".
RgbImage drawDetectionOverlay(const DepthImage& depth, const CameraModel& camera,
                              const DetectionResult& result,
                              const std::vector<TableCircle>& circles);

}  // namespace cgrasp::perception
