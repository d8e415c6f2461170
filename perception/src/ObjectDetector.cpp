#include "cgrasp/perception/ObjectDetector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "DepthSegmenter.h"
#include "OcclusionMerge.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/perception/ConvexHull.h"

namespace cgrasp::perception {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

double median(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// The top's height: a high percentile alone sits 1.6 sigma above the top under noise, so it
/// only seeds a window whose median is taken, twice, which centres on the top plateau.
/// `near` is scratch space (kept between objects and frames).
double topHeight(std::vector<double>& h, double window, std::vector<double>* near) {
  const auto rank = static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(h.size() - 1));
  std::nth_element(h.begin(), h.begin() + rank, h.end());
  double level = h[static_cast<size_t>(rank)];
  for (int round = 0; round < 2; ++round) {
    near->clear();
    for (double v : h) {
      if (std::abs(v - level) <= window) near->push_back(v);
    }
    if (near->empty()) break;
    level = median(*near);
  }
  return level;
}

PixelRays timedRays(const CameraModel& camera, double* seconds) {
  const Clock::time_point start = Clock::now();
  PixelRays rays(camera);
  *seconds = secondsSince(start);
  return rays;
}

}  // namespace

/// The footprint's hull without sorting every point: the points fall into columns of
/// kHullColumn in x, and only each column's lowest and highest z can be a hull vertex to
/// within the column width (any other point of the column lies within kHullColumn of the
/// segment between those two). So the hull is exact to 0.5 mm and costs one pass.
bool ObjectDetector::outline(const Segmentation& s, const std::uint32_t* begin,
                             const std::uint32_t* end, double tolerance,
                             std::vector<Eigen::Vector2d>* hull) {
  constexpr double kHullColumn = 0.0005;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const std::uint32_t* m = begin; m != end; ++m) {
    x0 = std::min(x0, s.foot_x[*m]);
    x1 = std::max(x1, s.foot_x[*m]);
  }
  const double column = std::max(kHullColumn, (x1 - x0) / 65536.0);
  const auto columns = static_cast<size_t>((x1 - x0) / column) + 1;
  low_.assign(columns, std::numeric_limits<std::uint32_t>::max());
  high_.assign(columns, std::numeric_limits<std::uint32_t>::max());
  for (const std::uint32_t* m = begin; m != end; ++m) {
    const auto c = static_cast<size_t>((s.foot_x[*m] - x0) / column);
    if (low_[c] == std::numeric_limits<std::uint32_t>::max() || s.foot_z[*m] < s.foot_z[low_[c]]) {
      low_[c] = *m;
    }
    if (high_[c] == std::numeric_limits<std::uint32_t>::max() ||
        s.foot_z[*m] > s.foot_z[high_[c]]) {
      high_[c] = *m;
    }
  }
  extremes_.clear();
  for (size_t c = 0; c < columns; ++c) {
    if (low_[c] == std::numeric_limits<std::uint32_t>::max()) continue;
    extremes_.emplace_back(s.foot_x[low_[c]], s.foot_z[low_[c]]);
    if (high_[c] != low_[c]) extremes_.emplace_back(s.foot_x[high_[c]], s.foot_z[high_[c]]);
  }
  *hull = convexHull(extremes_);
  if (hull->size() < 3) return false;
  *hull = simplifyConvexPolygon(*hull, tolerance);
  return true;
}

void validateOptions(const DetectionOptions& o, const OptionNamer& namer) {
  auto name = [&namer](const std::string& field) {
    return namer ? namer(field) : "options." + field;
  };
  auto fail = [&name](const std::string& key, const std::string& problem) {
    throw InputError(name(key) + ": " + problem);
  };
  if (!std::isfinite(o.min_height) || !(o.min_height > 0.0)) {
    fail("min_height", "must be a positive height in metres, got " + num(o.min_height));
  }
  if (!(o.max_height > o.min_height)) {
    fail("max_height", "must exceed " + name("min_height") + ", got " + num(o.max_height));
  }
  if (!std::isfinite(o.cell_size) || !(o.cell_size > 0.0)) {
    fail("cell_size", "must be positive, got " + num(o.cell_size));
  }
  if (o.min_cluster_points < 3) {
    fail("min_cluster_points", "must be at least 3, got " + std::to_string(o.min_cluster_points));
  }
  if (!(o.depth_noise >= 0.0) || !std::isfinite(o.depth_noise)) {
    fail("depth_noise", "must not be negative, got " + num(o.depth_noise));
  }
  if (!(o.depth_jump > 0.0) || !std::isfinite(o.depth_jump)) {
    fail("depth_jump", "must be positive, got " + num(o.depth_jump));
  }
  if (!(o.depth_jump_quadratic >= 0.0) || !std::isfinite(o.depth_jump_quadratic)) {
    fail("depth_jump_quadratic", "must not be negative, got " + num(o.depth_jump_quadratic));
  }
  if (o.plane_samples < 3) {
    fail("plane_samples", "must be at least 3, got " + std::to_string(o.plane_samples));
  }
  if (!(o.min_cluster_area >= 0.0)) fail("min_cluster_area", "must not be negative");
  if (!(o.simplify_tolerance >= 0.0) || !std::isfinite(o.simplify_tolerance)) {
    fail("simplify_tolerance", "must not be negative, got " + num(o.simplify_tolerance));
  }
  if (!(o.roi_min.x() < o.roi_max.x()) || !(o.roi_min.y() < o.roi_max.y())) {
    fail("roi", "minimum must be below maximum in x and z");
  }
  if (!(o.ransac.threshold > 0.0) || !std::isfinite(o.ransac.threshold)) {
    fail("ransac.threshold", "must be positive, got " + num(o.ransac.threshold));
  }
  if (o.ransac.max_iterations < 1) fail("ransac.max_iterations", "must be at least 1");
  if (!(o.ransac.max_tilt > 0.0 && o.ransac.max_tilt < 1.5707963267948966)) {
    fail("ransac.max_tilt", "must be in (0, pi/2), got " + num(o.ransac.max_tilt));
  }
  if (!(o.ransac.confidence > 0.0 && o.ransac.confidence < 1.0)) {
    fail("ransac.confidence", "must be in (0, 1), got " + num(o.ransac.confidence));
  }
}

ObjectDetector::ObjectDetector(const CameraModel& camera, const DetectionOptions& options)
    : options_((validateCamera(camera), validateOptions(options), options)),
      rays_(timedRays(camera, &setup_seconds_)),
      segmenter_(std::make_unique<DepthSegmenter>(rays_, options_)),
      pixel_object_(static_cast<size_t>(camera.width) * static_cast<size_t>(camera.height), -1) {}

ObjectDetector::~ObjectDetector() = default;

DetectionResult ObjectDetector::detect(const DepthImage& depth, const RgbImage* rgb) {
  const CameraModel& camera = rays_.camera();
  if (depth.width != camera.width || depth.height != camera.height ||
      depth.depth.size() != static_cast<size_t>(depth.width) * depth.height) {
    throw InputError("depth image is " + std::to_string(depth.width) + "x" +
                     std::to_string(depth.height) + " but camera " + camera.source + " is " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  if (rgb && (rgb->width != depth.width || rgb->height != depth.height)) {
    throw InputError("colour image is " + std::to_string(rgb->width) + "x" +
                     std::to_string(rgb->height) + " but the depth image is " +
                     std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                     " (it must be registered to the depth image)");
  }
  const DetectionOptions& o = options_;
  DetectionResult result;
  result.timing.camera_setup = setup_seconds_;
  const Clock::time_point start = Clock::now();

  // 1. Table plane from an even subsample of the pixels with a reading.
  Clock::time_point t = start;
  const int n_pixels = depth.width * depth.height;
  const int stride = std::max(
      1, static_cast<int>(std::sqrt(static_cast<double>(n_pixels) / std::max(1, o.plane_samples))));
  samples_.clear();
  for (int v = stride / 2; v < depth.height; v += stride) {
    for (int u = stride / 2; u < depth.width; u += stride) {
      const size_t i = depth.index(u, v);
      const double d = depth.depth[i];
      if (d > 0.0 && d >= camera.min_depth && d <= camera.max_depth) {
        samples_.push_back(rays_.point(i, d));
      }
    }
  }
  if (o.table == TableModel::Ransac) {
    RansacOptions ransac = o.ransac;
    ransac.max_scored_points = static_cast<int>(samples_.size()) + 1;
    result.table = fitPlaneRansac(samples_, ransac);
  } else {
    result.table = evaluatePlane(Plane{}, samples_, o.ransac.threshold);
    result.table.found = true;  // trusted by definition; the figures still tell how well
  }
  result.timing.table_plane = secondsSince(t);
  if (!result.table.found) {
    result.valid_pixels = depth.validCount();
    result.table.points = result.valid_pixels;
    result.timing.total = secondsSince(start);
    return result;
  }
  const Plane& plane = result.table.plane;

  // 2-4. Heights, image components, footprints, touching footprints merged.
  DepthSegmenter& seg = *segmenter_;
  t = Clock::now();
  seg.classify(depth, plane);
  result.timing.height_filter = secondsSince(t);
  t = Clock::now();
  seg.connect(depth);
  result.timing.clustering = secondsSince(t);
  t = Clock::now();
  seg.project(depth, plane);
  result.timing.back_projection = secondsSince(t);
  t = Clock::now();
  seg.merge();
  result.timing.merging = secondsSince(t);
  const Segmentation& s = seg.result();
  result.valid_pixels = s.valid_pixels;
  result.table.points = s.valid_pixels;
  result.table.inliers = s.table_inliers;
  result.table.rms = s.table_rms;
  result.above_table_points = s.in_band;
  result.rejected_clusters = s.rejected_clusters;

  // 5. Outlines.
  t = Clock::now();
  for (int k = 0; k < s.objects; ++k) {
    const std::uint32_t* begin = s.order.data() + s.offsets[static_cast<size_t>(k)];
    const std::uint32_t* end = s.order.data() + s.offsets[static_cast<size_t>(k) + 1];
    DetectedObject obj;
    if (static_cast<int>(end - begin) < o.min_cluster_points ||
        !outline(s, begin, end, o.simplify_tolerance, &obj.outline) ||
        signedArea(obj.outline) < o.min_cluster_area) {
      ++result.rejected_clusters;
      continue;
    }
    obj.area = signedArea(obj.outline);
    obj.centroid = areaCentroid(obj.outline);
    obj.points = static_cast<int>(end - begin);
    heights_.clear();
    Eigen::Vector3d color_sum = Eigen::Vector3d::Zero();
    for (const std::uint32_t* m = begin; m != end; ++m) {
      heights_.push_back(static_cast<double>(s.height[*m]));
      const std::uint32_t pixel = s.pixel[*m];
      const int u = static_cast<int>(pixel % static_cast<std::uint32_t>(depth.width));
      const int v = static_cast<int>(pixel / static_cast<std::uint32_t>(depth.width));
      obj.truncated =
          obj.truncated || u == 0 || v == 0 || u == depth.width - 1 || v == depth.height - 1;
      if (rgb) {
        const auto& c = rgb->pixels[pixel];
        color_sum += Eigen::Vector3d(c[0], c[1], c[2]);
      }
    }
    obj.height = topHeight(heights_, std::max(0.005, 3.0 * result.table.rms), &window_);
    if (rgb) {
      obj.has_color = true;
      obj.color = color_sum / (255.0 * static_cast<double>(obj.points));
    }
    for (const std::uint32_t* m = begin; m != end; ++m) {
      pixel_object_[s.pixel[*m]] = static_cast<std::int32_t>(result.objects.size());
    }
    result.objects.push_back(std::move(obj));
  }
  mergeOccludedParts(&result.objects, pixel_object_, s.weak_links, depth, camera, plane, o);
  for (std::uint32_t pixel : s.pixel) pixel_object_[pixel] = -1;
  std::sort(result.objects.begin(), result.objects.end(),
            [](const DetectedObject& a, const DetectedObject& b) {
              const double da = a.centroid.norm(), db = b.centroid.norm();
              if (da != db) return da < db;
              return a.centroid.x() < b.centroid.x();
            });
  for (size_t i = 0; i < result.objects.size(); ++i) {
    result.objects[i].id = o.id_prefix + "_" + std::to_string(i + 1);
  }
  result.timing.outlines = secondsSince(t);
  result.timing.total = secondsSince(start);
  return result;
}

DetectionResult detectObjects(const DepthImage& depth, const CameraModel& camera,
                              const DetectionOptions& options, const RgbImage* rgb) {
  validateOptions(options);
  ObjectDetector detector(camera, options);
  return detector.detect(depth, rgb);
}

std::vector<SceneObject> toSceneObjects(const DetectionResult& result) {
  std::vector<SceneObject> out;
  out.reserve(result.objects.size());
  for (const DetectedObject& o : result.objects) {
    out.push_back(SceneObject::makePolygon(o.id, o.outline));
  }
  return out;
}

}  // namespace cgrasp::perception
