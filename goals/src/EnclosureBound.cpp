#include "cgrasp/goals/EnclosureBound.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

double angleOf(const Eigen::Vector2d& v) {
  const double a = std::atan2(v.y(), v.x());
  return a < 0.0 ? a + kTwoPi : a;
}

/// The widest stretch of directions that no arc (lo, width) covers, lo in [0, 2 pi);
/// 2 pi for no arcs.
double widestGap(std::vector<Eigen::Vector2d>& arcs) {
  if (arcs.empty()) return kTwoPi;
  std::sort(arcs.begin(), arcs.end(),
            [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() < y.x(); });
  // Arcs that run past 2 pi also cover the start of the circle.
  double covered = arcs.front().x() + arcs.front().y();
  for (const auto& arc : arcs) covered = std::max(covered, arc.x() + arc.y() - kTwoPi);
  double gap = 0.0;
  for (size_t i = 1; i < arcs.size(); ++i) {
    if (arcs[i].x() > covered) gap = std::max(gap, arcs[i].x() - covered);
    covered = std::max(covered, arcs[i].x() + arcs[i].y());
  }
  return std::max(gap, arcs.front().x() + kTwoPi - covered);
}

}  // namespace

EnclosureBound::EnclosureBound(const SceneObject& target, const ObjectFrame& frame,
                               const ContactOptions& contacts, const EnclosureBoundOptions& options)
    : frame_(frame), contacts_(contacts), options_(options) {
  if (target.kind == SceneObject::Kind::Circle) {
    circle_ = decidable_ = true;
    center_ = target.center;
    radius_ = target.radius;
    return;
  }
  vertices_ = target.outline();
  const size_t n = vertices_.size();
  if (n < 3) return;
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d ab = vertices_[(i + 1) % n] - vertices_[i];
    edges_.push_back(ab);
    inverse_squared_length_.push_back(1.0 / ab.squaredNorm());
    // Counter-clockwise: the interior is to the left of each edge.
    normals_.push_back(angleOf(Eigen::Vector2d(-ab.y(), ab.x())));
  }
  // A vertex's normals lie between its edges' normals; only where those are half a turn
  // apart could that stretch hold the widest gap (header comment).
  decidable_ = true;
  for (size_t i = 0; i < n; ++i) {
    const double turn = std::abs(std::remainder(normals_[i] - normals_[(i + n - 1) % n], kTwoPi));
    if (turn >= kPi - options_.enclosure_margin - kAngleSlack) decidable_ = false;
  }
}

double EnclosureBound::add(const Eigen::Vector2d& p, double half_step, double reach,
                           std::vector<char>* edge_near, std::vector<Eigen::Vector2d>* arcs) const {
  const double threshold = reach + half_step + kSampleSlack;
  const double spread = half_step + kSampleSlack;
  const double beyond = (p - frame_.reference).norm() - (frame_.radius + threshold);
  if (beyond > 0.0) return beyond;
  if (circle_) {
    const Eigen::Vector2d d = p - center_;
    const double rho = d.norm();
    if (rho - radius_ > threshold) return rho - radius_ - threshold;
    if (rho <= spread + kClearance) return -1.0;  // the direction to the centre is free
    // Points within `spread` of p see the centre within asin(spread / rho) of p's view.
    const double half_width = std::asin(spread / rho);
    double lo = angleOf(-d) - half_width;
    if (lo < 0.0) lo += kTwoPi;
    arcs->emplace_back(lo, 2.0 * half_width);
    return 0.0;
  }
  const double threshold2 = threshold * threshold;
  double nearest2 = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < vertices_.size(); ++i) {
    const Eigen::Vector2d ap = p - vertices_[i];
    const double t = std::clamp(ap.dot(edges_[i]) * inverse_squared_length_[i], 0.0, 1.0);
    const double d2 = (ap - t * edges_[i]).squaredNorm();
    nearest2 = std::min(nearest2, d2);
    if (d2 <= threshold2) (*edge_near)[i] = 1;
  }
  const double nearest = std::sqrt(nearest2);
  // A point inside has the nearest edge's normal, whichever edge that is. Outside the
  // enclosing circle is outside the outline.
  const bool may_be_inside = (p - frame_.reference).squaredNorm() <= frame_.radius * frame_.radius;
  if (nearest <= spread + kClearance || (may_be_inside && detail::insidePolygon(vertices_, p)))
    return -1.0;
  return std::max(0.0, nearest - threshold);
}

bool EnclosureBound::ruledOut(const Arm& arm, const Configuration& q) const {
  if (!decidable_) return false;
  std::vector<char> edge_near(vertices_.size(), 0);
  std::vector<Eigen::Vector2d> arcs;  // (lo, width) of directions collected
  const int n = q.sections();
  std::vector<PlanarPose> tips(static_cast<size_t>(n) + 1);
  planarTips(q, tips.data());
  const double step = std::max(options_.coarse_step, 1e-4);
  for (int i = 0; i < n; ++i) {
    const double kappa = q.kappa[i];
    const double s = q.length[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(s / step)));
    const double h = s / steps;
    const double reach = arm.section(i).radius + contacts_.contact_tolerance;
    // Samples by turning the chord, as graspContacts steps (kSampleSlack covers the drift).
    const PlanarPose& base = tips[static_cast<size_t>(i)];
    Eigen::Vector2d chord = h * sinc(0.5 * kappa * h) * tangentAt(base.heading + 0.5 * kappa * h);
    const double c = std::cos(kappa * h), sn = std::sin(kappa * h);
    Eigen::Vector2d p = base.point;
    int skip_until = -1;
    for (int k = 0; k <= steps; ++k) {
      if (k == steps) p = tips[static_cast<size_t>(i) + 1].point;
      if (k > skip_until) {
        const double beyond = add(p, 0.5 * h, reach, &edge_near, &arcs);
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
  for (size_t i = 0; i < edge_near.size(); ++i) {
    if (edge_near[i]) arcs.emplace_back(normals_[i], 0.0);
  }
  return widestGap(arcs) >= kPi - options_.enclosure_margin + kAngleSlack;
}

bool enclosureRuledOut(const Arm& arm, const Configuration& q, const SceneObject& target,
                       const ObjectFrame& frame, const ContactOptions& contacts,
                       const EnclosureBoundOptions& options) {
  return EnclosureBound(target, frame, contacts, options).ruledOut(arm, q);
}

}  // namespace cgrasp
