#include "cgrasp/goals/EnclosureBound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "OutlineGeometry.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
// m: graspContacts steps its samples by turning a chord, which drifts by far less.
constexpr double kSampleSlack = 1e-6;
// m: a backbone point this close to the outline makes its normal a quotient of
// rounding errors (graspContacts divides by the distance): undecided.
constexpr double kClearance = 1e-4;
// rad: the widest gap must beat the margin by more than the normals' rounding.
constexpr double kAngleSlack = 1e-9;

/// A closed arc of directions [lo, lo + width], lo in [0, 2 pi).
struct DirectionArc {
  double lo = 0.0;
  double width = 0.0;
};

double angleOf(const Eigen::Vector2d& v) {
  const double a = std::atan2(v.y(), v.x());
  return a < 0.0 ? a + kTwoPi : a;
}

/// The shorter arc between two directions (a vertex's cone of normals).
DirectionArc between(double a, double b) {
  double d = std::remainder(b - a, kTwoPi);  // in [-pi, pi]
  double lo = d >= 0.0 ? a : a + d;
  if (lo < 0.0) lo += kTwoPi;
  return {lo, std::abs(d)};
}

/// The widest stretch of directions no arc covers (2 pi for no arcs).
double widestGap(std::vector<DirectionArc>& arcs) {
  if (arcs.empty()) return kTwoPi;
  std::sort(arcs.begin(), arcs.end(),
            [](const DirectionArc& x, const DirectionArc& y) { return x.lo < y.lo; });
  // Arcs that run past 2 pi also cover the start of the circle.
  double covered = arcs.front().lo + arcs.front().width;
  for (const auto& arc : arcs) covered = std::max(covered, arc.lo + arc.width - kTwoPi);
  double gap = 0.0;
  for (size_t i = 1; i < arcs.size(); ++i) {
    if (arcs[i].lo > covered) gap = std::max(gap, arcs[i].lo - covered);
    covered = std::max(covered, arcs[i].lo + arcs[i].width);
  }
  return std::max(gap, arcs.front().lo + kTwoPi - covered);
}

using detail::insidePolygon;

/// What the samples found near the outline.
class FeatureCollector {
 public:
  FeatureCollector(const SceneObject& target, const ObjectFrame& frame) : frame_(frame) {
    if (target.kind == SceneObject::Kind::Circle) {
      circle_ = true;
      center_ = target.center;
      radius_ = target.radius;
      return;
    }
    vertices_ = target.outline();
    if (vertices_.size() < 3) return;
    double area = 0.0;
    for (size_t i = 0; i < vertices_.size(); ++i) {
      const Eigen::Vector2d& a = vertices_[i];
      const Eigen::Vector2d& b = vertices_[(i + 1) % vertices_.size()];
      area += a.x() * b.y() - b.x() * a.y();
    }
    // The inward normal is to the left of each edge of a counter-clockwise outline.
    const double side = area >= 0.0 ? 1.0 : -1.0;
    for (size_t i = 0; i < vertices_.size(); ++i) {
      const Eigen::Vector2d ab = vertices_[(i + 1) % vertices_.size()] - vertices_[i];
      normals_.push_back(angleOf(side * Eigen::Vector2d(-ab.y(), ab.x())));
      edges_.push_back(ab);
      inverse_squared_length_.push_back(1.0 / ab.squaredNorm());
    }
    edge_near_.assign(vertices_.size(), 0);
    const size_t n = vertices_.size();
    for (size_t i = 0; i < n; ++i)
      cones_.push_back(between(normals_[(i + n - 1) % n], normals_[i]));
    vertex_near_.assign(n, 0);
  }

  /// False for an outline of fewer than three vertices (nothing to decide on).
  bool valid() const { return circle_ || vertices_.size() >= 3; }

  /// Records what backbone points within `half_step` of `p`, with tubes reaching
  /// `reach` beyond the backbone, could touch. Returns how much farther than that p is
  /// from every feature (0 when some feature is near), or -1 when undecided.
  double add(const Eigen::Vector2d& p, double half_step, double reach) {
    const double threshold = reach + half_step + kSampleSlack;
    const double beyond = (p - frame_.reference).norm() - (frame_.radius + threshold);
    if (beyond > 0.0) return beyond;
    return circle_ ? addForCircle(p, half_step, threshold) : addForPolygon(p, half_step, threshold);
  }

  double widestGap() {
    if (!circle_) {
      const size_t n = vertices_.size();
      for (size_t i = 0; i < n; ++i) {
        if (edge_near_[i]) arcs_.push_back({normals_[i], 0.0});
        if (vertex_near_[i]) arcs_.push_back(cones_[i]);
      }
    }
    return cgrasp::widestGap(arcs_);
  }

 private:
  double addForCircle(const Eigen::Vector2d& p, double half_step, double threshold) {
    const Eigen::Vector2d d = p - center_;
    const double rho = d.norm();
    if (rho - radius_ > threshold) return rho - radius_ - threshold;
    const double spread = half_step + kSampleSlack;
    if (rho <= spread + kClearance) return -1.0;  // the direction to the centre is free
    // Points within `spread` of p see the centre within asin(spread / rho) of p's view.
    const double half_width = std::asin(spread / rho);
    double lo = angleOf(-d) - half_width;
    if (lo < 0.0) lo += kTwoPi;
    arcs_.push_back({lo, 2.0 * half_width});
    return 0.0;
  }

  double addForPolygon(const Eigen::Vector2d& p, double half_step, double threshold) {
    const auto& v = vertices_;
    const double threshold2 = threshold * threshold;
    double nearest2 = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < v.size(); ++i) {
      const Eigen::Vector2d ap = p - v[i];
      const double t = std::clamp(ap.dot(edges_[i]) * inverse_squared_length_[i], 0.0, 1.0);
      const double d2 = (ap - t * edges_[i]).squaredNorm();
      nearest2 = std::min(nearest2, d2);
      // Vertex i lies on edge i: it is no nearer than the edge.
      if (d2 <= threshold2) {
        edge_near_[i] = 1;
        if (ap.squaredNorm() <= threshold2) vertex_near_[i] = 1;
      }
    }
    const double nearest = std::sqrt(nearest2);
    const double spread = half_step + kSampleSlack;
    // A point inside has the nearest edge's normal, whichever edge that is. Outside the
    // enclosing circle is outside the outline.
    const bool may_be_inside =
        (p - frame_.reference).squaredNorm() <= frame_.radius * frame_.radius;
    if (nearest <= spread + kClearance || (may_be_inside && insidePolygon(v, p))) return -1.0;
    return std::max(0.0, nearest - threshold);
  }

  ObjectFrame frame_;
  bool circle_ = false;
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<double> normals_;  // inward normal of edge i (from vertex i), as an angle
  std::vector<Eigen::Vector2d> edges_;
  std::vector<double> inverse_squared_length_;
  std::vector<char> edge_near_;
  std::vector<char> vertex_near_;
  std::vector<DirectionArc> cones_;  // vertex i's normals: between edges i - 1 and i
  std::vector<DirectionArc> arcs_;
};

}  // namespace

bool enclosureRuledOut(const Arm& arm, const Configuration& q, const SceneObject& target,
                       const ObjectFrame& frame, const ContactOptions& contacts,
                       const EnclosureBoundOptions& options) {
  FeatureCollector features(target, frame);
  if (!features.valid()) return false;
  const int n = q.sections();
  std::vector<PlanarPose> tips(static_cast<size_t>(n) + 1);
  planarTips(q, tips.data());
  const double step = std::max(options.coarse_step, 1e-4);
  for (int i = 0; i < n; ++i) {
    const double kappa = q.kappa[i];
    const double s = q.length[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(s / step)));
    const double h = s / steps;
    const double reach = arm.section(i).radius + contacts.contact_tolerance;
    // Samples by turning the chord, as graspContacts steps (kSampleSlack covers the drift).
    const PlanarPose& base = tips[static_cast<size_t>(i)];
    Eigen::Vector2d chord = h * sinc(0.5 * kappa * h) * tangentAt(base.heading + 0.5 * kappa * h);
    const double c = std::cos(kappa * h), sn = std::sin(kappa * h);
    Eigen::Vector2d p = base.point;
    int skip_until = -1;
    for (int k = 0; k <= steps; ++k) {
      if (k == steps) p = tips[static_cast<size_t>(i) + 1].point;
      if (k > skip_until) {
        const double beyond = features.add(p, 0.5 * h, reach);
        if (beyond < 0.0) return false;
        // The backbone moves at most h per sample: the samples within p's margin are
        // farther than the threshold from every feature, and outside, too.
        const double free_steps = std::floor(beyond / h * (1.0 - 1e-9));
        if (free_steps >= 1.0) skip_until = k + static_cast<int>(std::min(free_steps, 1e9));
      }
      p += chord;
      chord = Eigen::Vector2d(c * chord.x() - sn * chord.y(), sn * chord.x() + c * chord.y());
    }
  }
  return features.widestGap() >= kPi - options.enclosure_margin + kAngleSlack;
}

}  // namespace cgrasp
