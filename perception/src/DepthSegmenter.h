// Steps 2-4 of ObjectDetector (see ObjectDetector.h): per-pixel heights, image components
// with a depth-discontinuity test, footprints on the table, and the merge of touching
// footprints. Private to the module; every buffer is kept between frames.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cgrasp/perception/Image.h"
#include "cgrasp/perception/ObjectDetector.h"
#include "cgrasp/perception/PixelRays.h"
#include "cgrasp/perception/TablePlane.h"

namespace cgrasp::perception {

/// Candidate pixels (inside the height band) and the objects they form.
struct Segmentation {
  std::vector<std::uint32_t> pixel;    ///< image index of each candidate, in scan order
  std::vector<float> height;           ///< its height above the table, m
  std::vector<double> foot_x, foot_z;  ///< its footprint on the table (base frame), m
  /// Candidates grouped by object: object k owns order[offsets[k] .. offsets[k+1]).
  std::vector<std::uint32_t> order;
  std::vector<std::uint32_t> offsets;
  int objects = 0;
  /// Pixel pairs across a run of missing readings whose depth step is too large to join
  /// them outright and small enough to be one rim (see DepthSegmenter::connect).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> weak_links;
  int valid_pixels = 0;
  int table_inliers = 0;      ///< pixels within the RANSAC threshold of the plane
  double table_rms = 0.0;     ///< their RMS height, m
  int rejected_clusters = 0;  ///< image components too small even to merge (speckle)
  int in_band = 0;            ///< candidates inside the band and the region of interest
};

class DepthSegmenter {
 public:
  DepthSegmenter(const PixelRays& rays, const DetectionOptions& options);

  /// Step 2: heights, the band and flying pixels; table statistics.
  void classify(const DepthImage& depth, const Plane& plane);
  /// Step 3: image components (union-find over 8-neighbours that pass the depth test).
  void connect(const DepthImage& depth);
  /// Step 4a: footprints, the region of interest, speckle.
  void project(const DepthImage& depth, const Plane& plane);
  /// Step 4b: components whose footprints share or touch a grid cell become one object.
  void merge();

  const Segmentation& result() const { return seg_; }

 private:
  enum State : std::uint8_t { kNone = 0, kCandidate = 1 };

  std::uint32_t find(std::uint32_t i);
  std::uint32_t findComponent(std::uint32_t c);
  double jump(double depth) const {
    return options_.depth_jump + options_.depth_jump_quadratic * depth * depth;
  }

  const PixelRays& rays_;
  DetectionOptions options_;
  int width_, height_;
  Segmentation seg_;
  std::vector<std::uint8_t> state_;      // per pixel
  std::vector<std::uint32_t> parent_;    // per pixel: union-find over candidates
  std::vector<std::int32_t> component_;  // per pixel: dense component of a root
  std::vector<std::int32_t> comp_of_;    // per candidate: its component (-1: dropped)
  std::vector<std::uint32_t> comp_size_;
  std::vector<std::uint32_t> comp_parent_;  // union-find over components
  std::vector<std::int32_t> grid_;
  std::vector<std::int32_t> object_of_;  // per component root: dense object id
};

}  // namespace cgrasp::perception
