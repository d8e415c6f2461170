#include "cgrasp/goals/EnclosureBound.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "OutlineGeometry.h"
#include "cgrasp/kinematics/PlanarKinematics.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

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

/// Squared distance between the segments [a, b] and [c, d]: 0 where they cross, else the
/// nearest of an end to the other segment. `cda` and `cdb` are cross(c, d, a) and
/// cross(c, d, b), which the caller has already computed for its cull.
double segmentDistance2(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d, double cda,
                        double cdb) {
  const double abc = cross(a, b, c), abd = cross(a, b, d);
  if (((abc > 0.0 && abd < 0.0) || (abc < 0.0 && abd > 0.0)) &&
      ((cda > 0.0 && cdb < 0.0) || (cda < 0.0 && cdb > 0.0)))
    return 0.0;
  return std::min({squaredSegmentDistance(c, a, b), squaredSegmentDistance(d, a, b),
                   squaredSegmentDistance(a, c, d), squaredSegmentDistance(b, c, d)});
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
    edge_middles_.push_back(vertices_[i] + 0.5 * ab);
    edge_half_lengths_.push_back(0.5 * ab.norm());
    // Counter-clockwise: the interior is to the left of each edge.
    normals_.push_back(angleOf(Eigen::Vector2d(-ab.y(), ab.x())));
  }
  for (size_t i = 0; i < n; ++i) normal_order_.push_back(i);
  std::sort(normal_order_.begin(), normal_order_.end(),
            [this](size_t a, size_t b) { return normals_[a] < normals_[b]; });
  // A vertex's normals lie between its edges' normals; only where those are half a turn
  // apart could that stretch hold the widest gap (header comment).
  decidable_ = true;
  for (size_t i = 0; i < n; ++i) {
    const double turn = std::abs(std::remainder(normals_[i] - normals_[(i + n - 1) % n], kTwoPi));
    if (turn >= kPi - options_.enclosure_margin - kAngleSlack) decidable_ = false;
  }
}

double EnclosureBound::addCircle(const Eigen::Vector2d& p, double half_step, double reach,
                                 std::vector<Eigen::Vector2d>* arcs) const {
  const double threshold = reach + half_step + kSampleSlack;
  const double spread = half_step + kSampleSlack;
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

bool EnclosureBound::circleRuledOut(const Arm& arm, const Configuration& q,
                                    const PlanarPose* tips) const {
  std::vector<Eigen::Vector2d> arcs;  // (lo, width) of directions collected
  const double step = std::max(options_.coarse_step, 1e-4);
  for (int i = 0; i < q.sections(); ++i) {
    const double kappa = q.kappa[i];
    const double s = q.length[i];
    const int steps = std::max(1, static_cast<int>(std::ceil(s / step)));
    const double h = s / steps;
    const double reach = arm.section(i).radius + contacts_.contact_tolerance;
    // Samples by turning the chord, as graspContacts steps (kSampleSlack covers the drift).
    const PlanarPose& base = tips[i];
    Eigen::Vector2d chord = h * sinc(0.5 * kappa * h) * tangentAt(base.heading + 0.5 * kappa * h);
    const double c = std::cos(kappa * h), sn = std::sin(kappa * h);
    Eigen::Vector2d p = base.point;
    int skip_until = -1;
    for (int k = 0; k <= steps; ++k) {
      if (k == steps) p = tips[i + 1].point;
      if (k > skip_until) {
        const double beyond = addCircle(p, 0.5 * h, reach, &arcs);
        if (beyond < 0.0) return false;
        // The backbone moves at most h per sample: the samples within p's margin are
        // farther than the threshold from the circle, too.
        const double free_steps = std::floor(beyond / h * (1.0 - 1e-9));
        if (free_steps >= 1.0) skip_until = k + static_cast<int>(std::min(free_steps, 1e9));
      }
      p += chord;
      chord = Eigen::Vector2d(c * chord.x() - sn * chord.y(), sn * chord.x() + c * chord.y());
    }
  }
  return widestGap(arcs) >= kPi - options_.enclosure_margin + kAngleSlack;
}

bool EnclosureBound::polygonRuledOut(const Arm& arm, const Configuration& q,
                                     const PlanarPose* tips) const {
  const size_t n = vertices_.size();
  // Inside the outline, the contacts' normals are the nearest edge's, which need not be
  // near: undecided. The backbone is connected, so it gets inside only by crossing the
  // outline, which a chord within its slack of an edge shows below; only its base can
  // be inside unseen.
  const Eigen::Vector2d& base_point = tips[0].point;
  if ((base_point - frame_.reference).squaredNorm() <= frame_.radius * frame_.radius &&
      detail::insidePolygon(vertices_, base_point))
    return false;
  // The goal rates every free grasp with this: no allocation for outlines of up to 64 edges.
  std::array<char, 64> edge_near_small{};
  std::vector<char> edge_near_large(n > edge_near_small.size() ? n : 0, 0);
  char* edge_near = n > edge_near_small.size() ? edge_near_large.data() : edge_near_small.data();
  // Each section is cut into chords whose arcs stray at most `sagitta` from them, so every
  // backbone point lies within that of the chord polyline.
  const double sagitta_cap = std::max(options_.chord_sagitta, 1e-6);
  for (int i = 0; i < q.sections(); ++i) {
    const double kappa = q.kappa[i];
    const double s = q.length[i];
    const double bend = std::abs(kappa);
    // An arc piece of length h strays at most |kappa| h^2 / 8 from its chord; at most a
    // radian per piece keeps that formula's premise (the piece is a minor arc).
    const int pieces =
        std::max({1, static_cast<int>(std::ceil(s * std::sqrt(bend / (8.0 * sagitta_cap)))),
                  static_cast<int>(std::ceil(s * bend))});
    const double h = s / pieces;
    const double slack = bend * h * h / 8.0 + kSampleSlack;
    const double reach = arm.section(i).radius + contacts_.contact_tolerance + slack;
    const double reach2 = reach * reach;
    const double undecided = slack + kClearance, undecided2 = undecided * undecided;
    const double circle_reach = frame_.radius + reach;
    const PlanarPose& base = tips[i];
    Eigen::Vector2d chord = h * sinc(0.5 * kappa * h) * tangentAt(base.heading + 0.5 * kappa * h);
    const double c = std::cos(kappa * h), sn = std::sin(kappa * h);
    Eigen::Vector2d a = base.point;
    for (int k = 0; k < pieces; ++k) {
      const Eigen::Vector2d b = k + 1 == pieces ? tips[i + 1].point : Eigen::Vector2d(a + chord);
      // Beyond the enclosing circle by more than the reach: no edge is near.
      if (squaredSegmentDistance(frame_.reference, a, b) <= circle_reach * circle_reach) {
        const Eigen::Vector2d middle = 0.5 * (a + b);
        const double half_length = 0.5 * (b - a).norm();
        for (size_t e = 0; e < n; ++e) {
          // Segments are within their half-lengths of their middles: one far from the
          // other's middle is far from it.
          const double apart = half_length + edge_half_lengths_[e] + reach;
          if ((middle - edge_middles_[e]).squaredNorm() > apart * apart) continue;
          const Eigen::Vector2d& from = vertices_[e];
          const Eigen::Vector2d& to = vertices_[(e + 1) % n];
          // A chord whose ends lie on one side of the edge's line, both farther from it than
          // the distance that could still change something (the reach, or for an edge already
          // collected only the undecided band), is that far from the whole edge: most of a
          // wrap's chords, which follow the outline at about the tube radius.
          const double limit = (edge_near[e] ? undecided : reach) * 2.0 * edge_half_lengths_[e];
          const double ca = cross(from, to, a), cb = cross(from, to, b);
          if ((ca > limit && cb > limit) || (ca < -limit && cb < -limit)) continue;
          const double d2 = segmentDistance2(a, b, from, to, ca, cb);
          // On or almost on the outline (the normal there is a quotient of rounding
          // errors), or crossing it: undecided.
          if (d2 <= undecided2) return false;
          if (d2 <= reach2) edge_near[e] = 1;
        }
      }
      a = b;
      chord = Eigen::Vector2d(c * chord.x() - sn * chord.y(), sn * chord.x() + c * chord.y());
    }
  }
  // widestGap of the collected normals (points on the circle of directions), in the order
  // sorted once at construction.
  double gap = 0.0, first = 0.0, last = 0.0;
  bool any = false;
  for (size_t e : normal_order_) {
    if (!edge_near[e]) continue;
    if (any) {
      gap = std::max(gap, normals_[e] - last);
    } else {
      first = normals_[e];
      any = true;
    }
    last = normals_[e];
  }
  const double widest = any ? std::max(gap, first + kTwoPi - last) : kTwoPi;
  return widest >= kPi - options_.enclosure_margin + kAngleSlack;
}

bool EnclosureBound::ruledOut(const Arm& arm, const Configuration& q) const {
  if (!decidable_) return false;
  PlanarPose tips[kMaxSections + 1];  // a configuration holds at most kMaxSections
  planarTips(q, tips);
  return circle_ ? circleRuledOut(arm, q, tips) : polygonRuledOut(arm, q, tips);
}

bool enclosureRuledOut(const Arm& arm, const Configuration& q, const SceneObject& target,
                       const ObjectFrame& frame, const ContactOptions& contacts,
                       const EnclosureBoundOptions& options) {
  return EnclosureBound(target, frame, contacts, options).ruledOut(arm, q);
}

}  // namespace cgrasp
