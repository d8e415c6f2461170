/// \file DepthRenderer.h
/// A synthetic RGB-D view of the table for tests, demos and benchmarks: every pixel's ray
/// through the pinhole camera is intersected exactly with the table plane y = 0 and with
/// each object, a vertical prism standing on the table (polygon, box or cylinder of a given
/// height). The depth is the camera-frame z of the nearest hit, then optionally perturbed by
/// Gaussian noise and dropped out at random, from a fixed seed so a view is reproducible.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::perception {

/// An object standing on the table: its outline extruded from y = 0 to y = height.
struct Prism {
  SceneObject footprint;
  double height = 0.1;
};

struct RenderOptions {
  /// Standard deviation of the Gaussian depth noise, m (a Kinect v1 has about 2-3 mm at 1.2 m).
  double noise_sigma = 0.0;
  /// Fraction of pixels without a reading, drawn independently per pixel.
  double dropout = 0.0;
  std::uint64_t seed = 1;
  /// Extent of the table top in (x, z), m; rays that miss it and every object return nothing.
  Eigen::Vector2d table_min = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector2d table_max = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
};

/// A registered pair: depth and colour of the same pixels.
struct RenderedView {
  DepthImage depth;
  RgbImage color;
};

/// Renders the view (see the file comment). Depths outside the camera's depth range read 0.
/// Colours: the table grey, object i colour objectColor(i), its sides a little darker.
/// Throws InputError for invalid prisms (non-positive or non-finite height, < 3 vertices).
RenderedView renderView(const CameraModel& camera, const std::vector<Prism>& prisms,
                        const RenderOptions& options = {});

/// The depth image of renderView.
DepthImage renderDepth(const CameraModel& camera, const std::vector<Prism>& prisms,
                       const RenderOptions& options = {});

/// A distinct, saturated colour per object index (cycles after 8).
std::array<std::uint8_t, 3> objectColor(size_t index);

/// The objects extruded to `height`.
std::vector<Prism> extrude(const std::vector<SceneObject>& objects, double height);

}  // namespace cgrasp::perception
