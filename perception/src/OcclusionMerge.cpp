#include "OcclusionMerge.h"

#include <algorithm>
#include <cmath>

#include "cgrasp/perception/ConvexHull.h"

namespace cgrasp::perception {

namespace {

bool insideConvex(const std::vector<Eigen::Vector2d>& ccw, const Eigen::Vector2d& p) {
  for (size_t i = 0; i < ccw.size(); ++i) {
    const Eigen::Vector2d e = ccw[(i + 1) % ccw.size()] - ccw[i];
    const Eigen::Vector2d r = p - ccw[i];
    if (e.x() * r.y() - e.y() * r.x() < 0.0) return false;
  }
  return true;
}

class Judge {
 public:
  Judge(const std::vector<std::int32_t>& pixel_object, const std::vector<int>& group,
        const DepthImage& depth, const CameraModel& camera, const Plane& plane,
        const DetectionOptions& detection)
      : pixel_object_(pixel_object),
        group_(group),
        depth_(depth),
        camera_(camera),
        plane_(plane),
        detection_(detection) {}

  /// Whether the joined prism's top is consistent with the frame: of the samples the
  /// camera has evidence on, almost none is seen through, and enough are hidden behind a
  /// third object (a part hidden only behind one of the two parts proves nothing: the
  /// frame cannot tell a second object standing behind the first from its continuation).
  bool consistent(const std::vector<Eigen::Vector2d>& hull, double top, int a, int b,
                  const OcclusionMergeOptions& options) const {
    Eigen::Vector2d lo = hull.front(), hi = hull.front();
    for (const auto& v : hull) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    // At most about 1500 samples whatever the size.
    const double step = std::max(options.sample_step, std::sqrt((hi - lo).prod() / 1500.0));
    int seen = 0, hidden = 0, through = 0;
    const Eigen::Vector3d& n = plane_.normal;
    for (double x = lo.x() + step / 2; x < hi.x(); x += step) {
      for (double z = lo.y() + step / 2; z < hi.y(); z += step) {
        if (!insideConvex(hull, {x, z})) continue;
        const double y = -(plane_.offset + n.x() * x + n.z() * z) / n.y();
        double u = 0, v = 0, d = 0;
        if (!camera_.project(Eigen::Vector3d(x, y, z) + top * n, &u, &v, &d)) continue;
        const long iu = std::lround(u), iv = std::lround(v);
        if (iu < 0 || iv < 0 || iu >= depth_.width || iv >= depth_.height) continue;
        const size_t i = depth_.index(static_cast<int>(iu), static_cast<int>(iv));
        const double measured = depth_.depth[i];
        if (!(measured > 0.0)) continue;  // no reading: no evidence either way
        const double step_d = detection_.depth_jump + detection_.depth_jump_quadratic * d * d;
        const std::int32_t owner = pixel_object_[i];
        const bool part = owner >= 0 && (group_[static_cast<size_t>(owner)] == a ||
                                         group_[static_cast<size_t>(owner)] == b);
        if (measured < d - step_d) {
          hidden += part ? 0 : 1;  // behind a part itself: no evidence
        } else if (part) {
          ++seen;  // on a part's surface, or inside its hollow
        } else {
          ++through;
        }
      }
    }
    const int evidence = seen + hidden + through;
    return evidence > 0 && through <= options.max_seen_through * evidence &&
           hidden >= options.min_hidden * evidence;
  }

 private:
  const std::vector<std::int32_t>& pixel_object_;
  const std::vector<int>& group_;
  const DepthImage& depth_;
  const CameraModel& camera_;
  const Plane& plane_;
  const DetectionOptions& detection_;
};

}  // namespace

namespace {

/// Union of object indices; the smaller index stays the representative (it keeps its place).
class Groups {
 public:
  explicit Groups(size_t n) : group_(n) {
    for (size_t k = 0; k < n; ++k) group_[k] = static_cast<int>(k);
  }
  int of(size_t k) const { return group_[k]; }
  const std::vector<int>& all() const { return group_; }
  void absorb(int into, int from) {
    for (int& g : group_) {
      if (g == from) g = into;
    }
  }

 private:
  std::vector<int> group_;
};

void join(DetectedObject* into, const DetectedObject& part, double simplify) {
  std::vector<Eigen::Vector2d> joined = into->outline;
  joined.insert(joined.end(), part.outline.begin(), part.outline.end());
  const double wa = into->points, wb = part.points;
  if (into->has_color) into->color = (wa * into->color + wb * part.color) / (wa + wb);
  into->outline = simplifyConvexPolygon(convexHull(joined), simplify);
  into->area = signedArea(into->outline);
  into->centroid = areaCentroid(into->outline);
  into->points += part.points;
  into->height = std::max(into->height, part.height);
  into->truncated = into->truncated || part.truncated;
}

}  // namespace

void mergeOccludedParts(std::vector<DetectedObject>* objects,
                        const std::vector<std::int32_t>& pixel_object,
                        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& weak_links,
                        const DepthImage& depth, const CameraModel& camera, const Plane& plane,
                        const DetectionOptions& detection, const OcclusionMergeOptions& options) {
  std::vector<DetectedObject>& objs = *objects;
  Groups groups(objs.size());
  auto similarTops = [&](size_t a, size_t b) {
    return std::abs(objs[a].height - objs[b].height) <= options.max_height_difference;
  };
  // A rim: parts linked across missing readings with tops at one height.
  for (const auto& [p, q] : weak_links) {
    const std::int32_t oa = pixel_object[p], ob = pixel_object[q];
    if (oa < 0 || ob < 0) continue;
    const int a = groups.of(static_cast<size_t>(oa)), b = groups.of(static_cast<size_t>(ob));
    if (a == b || !similarTops(static_cast<size_t>(a), static_cast<size_t>(b))) continue;
    const int into = std::min(a, b), from = std::max(a, b);
    join(&objs[static_cast<size_t>(into)], objs[static_cast<size_t>(from)],
         detection.simplify_tolerance);
    groups.absorb(into, from);
  }
  // A part hidden in the middle: the joined prism is consistent with what the camera saw.
  const Judge judge(pixel_object, groups.all(), depth, camera, plane, detection);
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t a = 0; a < objs.size() && !merged; ++a) {
      if (groups.of(a) != static_cast<int>(a)) continue;
      for (size_t b = a + 1; b < objs.size() && !merged; ++b) {
        if (groups.of(b) != static_cast<int>(b) || !similarTops(a, b)) continue;
        std::vector<Eigen::Vector2d> joined = objs[a].outline;
        joined.insert(joined.end(), objs[b].outline.begin(), objs[b].outline.end());
        const std::vector<Eigen::Vector2d> hull = convexHull(joined);
        if (hull.size() < 3) continue;
        const double top = std::min(objs[a].height, objs[b].height);
        if (!judge.consistent(hull, top, static_cast<int>(a), static_cast<int>(b), options)) {
          continue;
        }
        join(&objs[a], objs[b], detection.simplify_tolerance);
        groups.absorb(static_cast<int>(a), static_cast<int>(b));
        merged = true;
      }
    }
  }
  size_t kept = 0;
  for (size_t k = 0; k < objs.size(); ++k) {
    if (groups.of(k) != static_cast<int>(k)) continue;
    if (kept != k) objs[kept] = std::move(objs[k]);  // never a self-move: it would empty it
    ++kept;
  }
  objs.resize(kept);
}

}  // namespace cgrasp::perception
