/// \file ObjectDetector.h
/// Objects on the table from one depth frame (paper, Sec. II-B), seen from overhead or
/// obliquely (up to about 60 degrees off the table normal, 0.5 to 2 m away). Everything
/// works on the depth image itself:
///  1. the table plane: RANSAC on an evenly subsampled set of pixels (or the calibrated
///     y = 0);
///  2. each pixel's height above it, from precomputed per-pixel rays (PixelRays); pixels in
///     the height band are candidates, isolated depth spikes (flying pixels at edges) are
///     dropped;
///  3. candidates that are neighbours in the image with depths closer than a threshold that
///     grows with depth (the sensor's quantisation does) form image components, so an
///     object seen obliquely stays whole even where its points fall apart on the table
///     (a bowl's rim and inner wall);
///  4. components whose footprints on the table touch (adjacent cells of a `cell_size`
///     grid) are one object, as objects that touch are one grasp target;
///  5. each object large enough is outlined by the convex hull of its footprint, simplified.
/// Objects are numbered by the distance of their centroid from the arm base, so the same view
/// always gives the same ids.
///
/// What the outline means: a prism's top face drops exactly onto its footprint, and the
/// visible sides onto its edges, so the hull approaches the footprint to within about one
/// pixel's footprint on the table. A non-convex object is reported as its convex hull.
/// Everything above the table counts, the arm included: keep it out of view or out of the
/// region of interest.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"
#include "cgrasp/perception/PixelRays.h"
#include "cgrasp/perception/TablePlane.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp::perception {

/// Where the table plane comes from.
enum class TableModel {
  Ransac,     ///< estimated from the frame (robust to a slightly wrong camera pose)
  Calibrated  ///< the base frame's y = 0, trusting the camera pose
};

struct DetectionOptions {
  TableModel table = TableModel::Ransac;
  RansacOptions ransac;
  /// Height band above the table, m: below min_height is table and noise, above
  /// max_height is not an object on the table (a hand, the camera mount).
  double min_height = 0.01;
  double max_height = 1.0;
  /// The sensor's depth noise at 1 m, m; it grows with depth squared (structured light and
  /// stereo quantise disparity). The lowest object point is max(min_height, 3 noise d^2) at
  /// depth d, so a distant table's quantisation steps never become objects.
  double depth_noise = 0.0025;
  /// Image neighbours belong to one surface while their depths differ by at most
  /// depth_jump + depth_jump_quadratic * d^2 (m, d in m): larger steps are an occluding edge.
  double depth_jump = 0.01;
  double depth_jump_quadratic = 0.02;
  /// Grid cell on the table, m: image components with footprints in the same or adjacent
  /// cells are one object (touching objects are one target).
  double cell_size = 0.005;
  /// A cluster is an object only with at least this many points and this footprint
  /// (area of its outline, m^2); smaller ones are noise or speckle.
  int min_cluster_points = 30;
  double min_cluster_area = 2e-4;
  /// Pixels subsampled (evenly) for the table plane's RANSAC.
  int plane_samples = 6000;
  /// Simplification of the hull (see simplifyConvexPolygon), m; 0 keeps every hull vertex.
  double simplify_tolerance = 0.002;
  /// Region of interest on the table (x, z), m: points outside are ignored.
  Eigen::Vector2d roi_min = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector2d roi_max = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  /// Ids are id_prefix + "_" + rank (1 = nearest the base).
  std::string id_prefix = "object";
};

/// One detected object.
struct DetectedObject {
  std::string id;
  /// Convex outline on the table, counter-clockwise in (x, z), m.
  std::vector<Eigen::Vector2d> outline;
  /// Height of the object's top above the table, m: the median of the points near the 95th
  /// percentile (within 3x the table's RMS, at least 5 mm), so noise does not inflate it.
  double height = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  ///< outline's area centroid
  double area = 0.0;                                   ///< outline's area, m^2
  int points = 0;                                      ///< points in the cluster
  /// The object reaches the image border: its outline is only the part in view.
  bool truncated = false;
  /// Mean colour of the object's pixels (0..1), when a colour image was given.
  bool has_color = false;
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
};

/// Wall-clock time of each step, seconds.
struct DetectionTiming {
  double table_plane = 0.0;      ///< subsampling and RANSAC
  double height_filter = 0.0;    ///< per-pixel height, band and flying-pixel test
  double clustering = 0.0;       ///< image components
  double back_projection = 0.0;  ///< footprints of the candidates on the table
  double merging = 0.0;          ///< touching footprints joined on the table grid
  double outlines = 0.0;         ///< hulls, heights, colours, ids
  double total = 0.0;            ///< from the decoded frame to the objects
  /// The camera's per-pixel rays, once per camera (ObjectDetector's constructor); not part
  /// of `total`, which a stream of frames pays per frame.
  double camera_setup = 0.0;
};

struct DetectionResult {
  PlaneFit table;  ///< the table plane used (found == false: no table, no objects)
  std::vector<DetectedObject> objects;
  DetectionTiming timing;
  int valid_pixels = 0;        ///< pixels with a reading inside the camera's depth range
  int above_table_points = 0;  ///< points inside the height band and the region of interest
  int rejected_clusters = 0;   ///< clusters too small to be objects
};

/// What a caller calls each field of DetectionOptions ("min_height", "ransac.threshold",
/// ...) in its error messages: a command line names its options, a config file its keys.
using OptionNamer = std::function<std::string(const std::string& field)>;

/// Throws InputError naming the first unusable field (through `name`: by default
/// "options.<field>").
void validateOptions(const DetectionOptions& options, const OptionNamer& name = nullptr);

class DepthSegmenter;
struct Segmentation;

/// A detector for one camera: the per-pixel rays and every buffer are made once, so a frame
/// costs no allocation proportional to its pixels. Not thread-safe: one per thread.
class ObjectDetector {
 public:
  /// Throws InputError for invalid options or camera.
  ObjectDetector(const CameraModel& camera, const DetectionOptions& options = {});
  ~ObjectDetector();
  ObjectDetector(const ObjectDetector&) = delete;
  ObjectDetector& operator=(const ObjectDetector&) = delete;

  /// Detects the objects in a frame of this camera. `rgb`, if given, must be registered to
  /// the depth image (same size, pixel for pixel) and only colours the objects. Throws
  /// InputError when the image sizes do not match the camera.
  DetectionResult detect(const DepthImage& depth, const RgbImage* rgb = nullptr);

  const CameraModel& camera() const { return rays_.camera(); }
  const DetectionOptions& options() const { return options_; }

 private:
  bool outline(const Segmentation& s, const std::uint32_t* begin, const std::uint32_t* end,
               double tolerance, std::vector<Eigen::Vector2d>* hull);

  DetectionOptions options_;
  double setup_seconds_ = 0.0;  // before rays_, which sets it
  PixelRays rays_;
  std::unique_ptr<DepthSegmenter> segmenter_;
  std::vector<std::int32_t> pixel_object_;  // per pixel: the object owning it, -1 none
  // Scratch kept between frames.
  std::vector<Eigen::Vector3d> samples_;
  std::vector<double> heights_, window_;
  std::vector<std::uint32_t> low_, high_;
  std::vector<Eigen::Vector2d> extremes_;
};

/// Detects the objects in a depth frame taken by `camera` (a one-shot ObjectDetector).
/// Throws InputError when the image sizes do not match the camera or the options are invalid.
DetectionResult detectObjects(const DepthImage& depth, const CameraModel& camera,
                              const DetectionOptions& options = {}, const RgbImage* rgb = nullptr);

/// The detected outlines as scene polygons (CONVENTIONS.md §6), same ids and order.
std::vector<SceneObject> toSceneObjects(const DetectionResult& result);

}  // namespace cgrasp::perception
