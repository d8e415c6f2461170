#include "cgrasp/perception/ObjectDetector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>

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

/// Union-find over cells, with path halving; small ids win so labels are deterministic.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  size_t find(size_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(size_t a, size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<size_t> parent_;
};

/// Grid cell key: ix and iz offset into unsigned 32-bit halves, ordered by (ix, iz).
std::uint64_t cellKey(std::int64_t ix, std::int64_t iz) {
  const auto bias = std::int64_t{1} << 31;
  return (static_cast<std::uint64_t>(ix + bias) << 32) | static_cast<std::uint64_t>(iz + bias);
}

Eigen::Vector2d areaCentroid(const std::vector<Eigen::Vector2d>& p, double area) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    c += (a + b) * (a.x() * b.y() - b.x() * a.y());
  }
  return c / (6.0 * area);
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// The top's height: a high percentile alone sits 1.6 sigma above the top under noise, so it
/// only seeds a window whose median is taken, twice, which centres on the top plateau.
double topHeight(std::vector<double> h, double window) {
  const auto rank = static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(h.size() - 1));
  std::nth_element(h.begin(), h.begin() + rank, h.end());
  double level = h[static_cast<size_t>(rank)];
  for (int round = 0; round < 2; ++round) {
    std::vector<double> near;
    for (double v : h) {
      if (std::abs(v - level) <= window) near.push_back(v);
    }
    if (near.empty()) break;
    level = median(std::move(near));
  }
  return level;
}

}  // namespace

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

DetectionResult detectObjects(const DepthImage& depth, const CameraModel& camera,
                              const DetectionOptions& o, const RgbImage* rgb) {
  validateOptions(o);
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
  DetectionResult result;
  const Clock::time_point start = Clock::now();

  // 1. Back-projection. The per-column and per-row ray factors are shared by all pixels.
  Clock::time_point t = Clock::now();
  std::vector<double> ray_x(static_cast<size_t>(depth.width)),
      ray_y(static_cast<size_t>(depth.height));
  for (int u = 0; u < depth.width; ++u) {
    ray_x[static_cast<size_t>(u)] = (u - camera.intrinsics.cx) / camera.intrinsics.fx;
  }
  for (int v = 0; v < depth.height; ++v) {
    ray_y[static_cast<size_t>(v)] = (v - camera.intrinsics.cy) / camera.intrinsics.fy;
  }
  std::vector<Eigen::Vector3d> points;
  std::vector<std::uint32_t> pixel_of;
  points.reserve(depth.depth.size());
  pixel_of.reserve(depth.depth.size());
  const Eigen::Matrix3d& R = camera.rotation;
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const double d = depth.at(u, v);
      if (!(d > 0.0) || !std::isfinite(d) || d < camera.min_depth || d > camera.max_depth) {
        continue;
      }
      const Eigen::Vector3d p_cam(d * ray_x[static_cast<size_t>(u)],
                                  d * ray_y[static_cast<size_t>(v)], d);
      points.push_back(R * p_cam + camera.translation);
      pixel_of.push_back(static_cast<std::uint32_t>(depth.index(u, v)));
    }
  }
  result.valid_pixels = static_cast<int>(points.size());
  result.timing.back_projection = secondsSince(t);

  // 2. Table plane.
  t = Clock::now();
  if (o.table == TableModel::Ransac) {
    result.table = fitPlaneRansac(points, o.ransac);
  } else {
    result.table = evaluatePlane(Plane{}, points, o.ransac.threshold);
    result.table.found = true;  // trusted by definition; the figures still tell how well
  }
  result.timing.table_plane = secondsSince(t);
  if (!result.table.found) {
    result.timing.total = secondsSince(start);
    return result;
  }
  const Plane& plane = result.table.plane;

  // 3. Height band, then the drop onto the table along its normal.
  t = Clock::now();
  std::vector<Eigen::Vector2d> flat;
  std::vector<double> heights;
  std::vector<std::uint32_t> flat_pixel;
  for (size_t i = 0; i < points.size(); ++i) {
    const double h = plane.height(points[i]);
    if (h < o.min_height || h > o.max_height) continue;
    const Eigen::Vector3d q = points[i] - h * plane.normal;
    const Eigen::Vector2d xz(q.x(), q.z());
    if ((xz.array() < o.roi_min.array()).any() || (xz.array() > o.roi_max.array()).any()) {
      continue;
    }
    flat.push_back(xz);
    heights.push_back(h);
    flat_pixel.push_back(pixel_of[i]);
  }
  result.above_table_points = static_cast<int>(flat.size());
  result.timing.height_filter = secondsSince(t);

  // 4. Occupancy grid clustering: sort points by cell, unite 8-connected occupied cells.
  t = Clock::now();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(flat.size());
  for (size_t i = 0; i < flat.size(); ++i) {
    const auto ix = static_cast<std::int64_t>(std::floor(flat[i].x() / o.cell_size));
    const auto iz = static_cast<std::int64_t>(std::floor(flat[i].y() / o.cell_size));
    keyed[i] = {cellKey(ix, iz), static_cast<std::uint32_t>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::uint64_t> cells;
  std::vector<size_t> cell_of_entry(keyed.size());
  for (size_t i = 0; i < keyed.size(); ++i) {
    if (cells.empty() || cells.back() != keyed[i].first) cells.push_back(keyed[i].first);
    cell_of_entry[i] = cells.size() - 1;
  }
  DisjointSets sets(cells.size());
  auto lookup = [&](std::uint64_t key) -> std::ptrdiff_t {
    const auto it = std::lower_bound(cells.begin(), cells.end(), key);
    return (it != cells.end() && *it == key) ? it - cells.begin() : -1;
  };
  const auto bias = std::int64_t{1} << 31;
  for (size_t c = 0; c < cells.size(); ++c) {
    const auto ix = static_cast<std::int64_t>(cells[c] >> 32) - bias;
    const auto iz = static_cast<std::int64_t>(cells[c] & 0xffffffffu) - bias;
    // The four "forward" neighbours; the other four see this cell as theirs.
    const std::uint64_t next[4] = {cellKey(ix, iz + 1), cellKey(ix + 1, iz - 1),
                                   cellKey(ix + 1, iz), cellKey(ix + 1, iz + 1)};
    for (std::uint64_t key : next) {
      const std::ptrdiff_t other = lookup(key);
      if (other >= 0) sets.unite(c, static_cast<size_t>(other));
    }
  }
  std::vector<std::ptrdiff_t> cluster_of_root(cells.size(), -1);
  std::vector<std::vector<std::uint32_t>> clusters;
  std::vector<size_t> cluster_cells;
  for (size_t c = 0; c < cells.size(); ++c) {
    const size_t root = sets.find(c);
    if (cluster_of_root[root] < 0) {
      cluster_of_root[root] = static_cast<std::ptrdiff_t>(clusters.size());
      clusters.emplace_back();
      cluster_cells.push_back(0);
    }
    ++cluster_cells[static_cast<size_t>(cluster_of_root[root])];
  }
  for (size_t i = 0; i < keyed.size(); ++i) {
    const size_t root = sets.find(cell_of_entry[i]);
    clusters[static_cast<size_t>(cluster_of_root[root])].push_back(keyed[i].second);
  }
  result.timing.clustering = secondsSince(t);

  // 5. Outlines.
  t = Clock::now();
  const double cell_area = o.cell_size * o.cell_size;
  for (size_t k = 0; k < clusters.size(); ++k) {
    const std::vector<std::uint32_t>& members = clusters[k];
    if (static_cast<int>(members.size()) < o.min_cluster_points ||
        static_cast<double>(cluster_cells[k]) * cell_area < o.min_cluster_area) {
      ++result.rejected_clusters;
      continue;
    }
    std::vector<Eigen::Vector2d> pts;
    pts.reserve(members.size());
    for (std::uint32_t i : members) pts.push_back(flat[i]);
    std::vector<Eigen::Vector2d> hull = convexHull(std::move(pts));
    if (hull.size() < 3) {
      ++result.rejected_clusters;
      continue;
    }
    hull = simplifyConvexPolygon(hull, o.simplify_tolerance);
    DetectedObject obj;
    obj.area = signedArea(hull);
    obj.centroid = areaCentroid(hull, obj.area);
    obj.outline = std::move(hull);
    obj.points = static_cast<int>(members.size());
    std::vector<double> h;
    h.reserve(members.size());
    for (std::uint32_t i : members) h.push_back(heights[i]);
    obj.height = topHeight(std::move(h), std::max(0.005, 3.0 * result.table.rms));
    if (rgb) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (std::uint32_t i : members) {
        const auto& c = rgb->pixels[flat_pixel[i]];
        sum += Eigen::Vector3d(c[0], c[1], c[2]);
      }
      obj.has_color = true;
      obj.color = sum / (255.0 * static_cast<double>(members.size()));
    }
    result.objects.push_back(std::move(obj));
  }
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

std::vector<SceneObject> toSceneObjects(const DetectionResult& result) {
  std::vector<SceneObject> out;
  out.reserve(result.objects.size());
  for (const DetectedObject& o : result.objects) {
    out.push_back(SceneObject::makePolygon(o.id, o.outline));
  }
  return out;
}

}  // namespace cgrasp::perception
