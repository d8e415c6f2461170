/// \file ObjectDetector.h
/// Objects on the table from one overhead depth frame (paper, Sec. II-B): the frame is
/// back-projected into the arm base frame, the table plane is found (RANSAC, or taken as the
/// calibrated y = 0), points inside a height band above it are dropped onto the table,
/// clustered as 8-connected cells of an occupancy grid in (x, z), and each cluster large
/// enough to be an object is outlined by its convex hull, optionally simplified. Objects are
/// numbered by the distance of their centroid from the arm base, so the same view always
/// gives the same ids.
///
/// What the outline means: a prism's top face projects exactly onto its footprint, and the
/// visible sides project onto its edges, so the hull approaches the footprint to within
/// about one pixel's footprint on the table (2-3 mm for a Kinect at 1.2 m). A non-convex
/// object is reported as its convex hull; two objects closer than about one grid cell merge.
/// Everything above the table counts, the arm included: keep it out of view or out of the
/// region of interest.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "cgrasp/perception/Camera.h"
#include "cgrasp/perception/Image.h"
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
  /// Occupancy grid cell on the table, m. Must exceed the spacing of the projected points
  /// (about depth / fx) or objects fragment; objects closer than a cell merge.
  double cell_size = 0.005;
  /// A cluster is an object only with at least this many points and this footprint
  /// (occupied cells times cell area, m^2); smaller ones are noise or speckle.
  int min_cluster_points = 30;
  double min_cluster_area = 2e-4;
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
  /// Mean colour of the object's pixels (0..1), when a colour image was given.
  bool has_color = false;
  Eigen::Vector3d color = Eigen::Vector3d::Zero();
};

/// Wall-clock time of each step, seconds.
struct DetectionTiming {
  double back_projection = 0.0;
  double table_plane = 0.0;
  double height_filter = 0.0;
  double clustering = 0.0;
  double outlines = 0.0;
  double total = 0.0;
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

/// Detects the objects in a depth frame taken by `camera`. `rgb`, if given, must be
/// registered to the depth image (same size, pixel for pixel, as the Kinect's registered
/// mode) and only colours the objects. Throws InputError when the image sizes do not match
/// the camera or the options are invalid.
DetectionResult detectObjects(const DepthImage& depth, const CameraModel& camera,
                              const DetectionOptions& options = {}, const RgbImage* rgb = nullptr);

/// The detected outlines as scene polygons (CONVENTIONS.md §6), same ids and order.
std::vector<SceneObject> toSceneObjects(const DetectionResult& result);

}  // namespace cgrasp::perception
