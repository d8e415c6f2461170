#include "cgrasp/perception/DetectionOverlay.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Raster.h"
#include "cgrasp/perception/DepthRenderer.h"

namespace cgrasp::perception {

namespace {

/// A perceptually ordered ramp (red near, through yellow and green, to blue far).
raster::Color ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(1.5 - std::abs(4.0 * t - 1.0), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4.0 * t - 2.0), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4.0 * t - 3.0), 0.0, 1.0);
  return {static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g),
          static_cast<std::uint8_t>(255 * b)};
}

/// The image point of table point (x, z): on the plane, y solves normal . p + offset = 0.
bool projectOnTable(const CameraModel& camera, const Plane& plane, const Eigen::Vector2d& xz,
                    double above, Eigen::Vector2d* pixel) {
  const Eigen::Vector3d& n = plane.normal;
  const double y = -(plane.offset + n.x() * xz.x() + n.z() * xz.y()) / n.y();
  const Eigen::Vector3d p = Eigen::Vector3d(xz.x(), y, xz.y()) + above * n;
  double u = 0, v = 0, d = 0;
  if (!camera.project(p, &u, &v, &d)) return false;
  *pixel = {u, v};
  return true;
}

void polyline(RgbImage* image, const CameraModel& camera, const Plane& plane,
              const std::vector<Eigen::Vector2d>& points, double above, const raster::Color& c,
              int width, bool dashed) {
  // Edges are subdivided: under lens distortion a straight table edge is a curve in the image.
  constexpr int kPieces = 8;
  int piece = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    for (int k = 0; k < kPieces; ++k, ++piece) {
      Eigen::Vector2d p, q;
      if (dashed && piece % 2) continue;
      if (projectOnTable(camera, plane, a + (b - a) * k / kPieces, above, &p) &&
          projectOnTable(camera, plane, a + (b - a) * (k + 1) / kPieces, above, &q)) {
        raster::line(image, p.x(), p.y(), q.x(), q.y(), c, width);
      }
    }
  }
}

}  // namespace

RgbImage drawDetectionOverlay(const DepthImage& depth, const CameraModel& camera,
                              const DetectionResult& result,
                              const std::vector<TableCircle>& circles) {
  RgbImage image(depth.width, depth.height);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double d : depth.depth) {
    if (d > 0.0 && std::isfinite(d)) {
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
  }
  const double span = hi > lo ? hi - lo : 1.0;
  for (size_t i = 0; i < depth.depth.size(); ++i) {
    const double d = depth.depth[i];
    if (!(d > 0.0) || !std::isfinite(d)) continue;  // no reading stays black
    raster::Color c = ramp((d - lo) / span);
    if (result.table.found) {
      // The table dimmed, so what stands on it stands out.
      const int u = static_cast<int>(i % static_cast<size_t>(depth.width));
      const int v = static_cast<int>(i / static_cast<size_t>(depth.width));
      const double h = result.table.plane.height(camera.backProject(u, v, d));
      if (std::abs(h) < 0.01) {
        for (auto& ch : c) ch = static_cast<std::uint8_t>(ch / 3);
      }
    }
    image.pixels[i] = c;
  }
  if (!result.table.found) return image;
  const Plane& plane = result.table.plane;
  for (size_t k = 0; k < result.objects.size(); ++k) {
    const DetectedObject& obj = result.objects[k];
    const raster::Color white = {255, 255, 255};
    const auto accent = objectColor(k);
    // The footprint on the table, and the same outline at the object's top height.
    polyline(&image, camera, plane, obj.outline, 0.0, white, 3, false);
    polyline(&image, camera, plane, obj.outline, 0.0, accent, 1, false);
    polyline(&image, camera, plane, obj.outline, obj.height, accent, 1, true);
    if (k < circles.size()) {
      std::vector<Eigen::Vector2d> ring;
      for (int i = 0; i < 90; ++i) {
        const double a = i * 2.0 * 3.141592653589793 / 90;
        ring.push_back(circles[k].center +
                       circles[k].radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      polyline(&image, camera, plane, ring, 0.0, white, 2, true);
    }
    Eigen::Vector2d label;
    if (projectOnTable(camera, plane, obj.centroid, obj.height, &label)) {
      const std::string text = obj.truncated ? obj.id + " cut" : obj.id;
      raster::text(&image, static_cast<int>(label.x()) - 6 * static_cast<int>(text.size()),
                   static_cast<int>(label.y()) - 8, text, white, 2);
    }
  }
  return image;
}

}  // namespace cgrasp::perception
