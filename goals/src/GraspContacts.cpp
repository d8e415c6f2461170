#include "cgrasp/goals/GraspContacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "OutlineGeometry.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp {

namespace {

/// The outline in the form the distance queries need (built once per call).
struct Outline {
  bool circle = false;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;                    // a polygon's: its minimum enclosing circle
  std::vector<Eigen::Vector2d> vertices;  // counter-clockwise
};

struct Nearest {
  Eigen::Vector2d point;
  Eigen::Vector2d normal;  // into the object
  double signed_distance;  // negative inside
};

using detail::insidePolygon;

Nearest nearest(const Outline& o, const Eigen::Vector2d& p) {
  if (o.circle) {
    const Eigen::Vector2d d = p - o.center;
    const double length = d.norm();
    // The centre itself has no preferred direction; any unit vector will do.
    const Eigen::Vector2d out =
        length > 1e-15 ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1, 0);
    return {o.center + o.radius * out, -out, length - o.radius};
  }
  const auto& v = o.vertices;
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d point = v.front();
  size_t edge = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d ab = v[(i + 1) % v.size()] - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d q = a + t * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      point = q;
      edge = i;
    }
  }
  const double distance = std::sqrt(best);
  // Outside the enclosing circle is outside the outline: no crossing count needed.
  const bool inside = (p - o.center).squaredNorm() < o.radius * o.radius && insidePolygon(v, p);
  Eigen::Vector2d normal;
  if (!inside && distance > 1e-12) {
    normal = (point - p) / distance;  // a vertex against the round tube: the tube's normal
  } else {
    // Inside (or on) the outline: push out through the nearest edge. For a
    // counter-clockwise outline the interior is to the left of each edge.
    const Eigen::Vector2d ab = v[(edge + 1) % v.size()] - v[edge];
    normal = Eigen::Vector2d(-ab.y(), ab.x()).normalized();
  }
  return {point, normal, inside ? -distance : distance};
}

double turn(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
}

/// Thins one arc of contact (samples in backbone order) into `out`, both ends kept.
void thinArc(const std::vector<GraspContact>& arc, const ContactOptions& options,
             std::vector<GraspContact>* out) {
  if (arc.empty()) return;
  const size_t first = out->size();
  const size_t cap = static_cast<size_t>(std::max(2, options.max_arc_contacts));
  out->push_back(arc.front());
  for (size_t j = 1; j + 1 < arc.size(); ++j) {
    const GraspContact& kept = out->back();
    if ((arc[j].point - kept.point).norm() >= options.contact_spacing ||
        turn(arc[j].normal, kept.normal) >= options.normal_turn)
      out->push_back(arc[j]);
  }
  if (arc.size() < 2) return;
  // The far end replaces an interior contact that sits too close to it.
  const GraspContact& kept = out->back();
  if (out->size() - first > 1 &&
      (arc.back().point - kept.point).norm() < 0.5 * options.contact_spacing &&
      turn(arc.back().normal, kept.normal) < 0.5 * options.normal_turn)
    out->pop_back();
  out->push_back(arc.back());
  if (out->size() - first <= cap) return;
  // Too many: the cap's worth, evenly spread over the arc's samples (equally spaced
  // along the backbone), both ends included.
  out->resize(first);
  for (size_t j = 0; j < cap; ++j)
    out->push_back(arc[(j * (arc.size() - 1) + (cap - 1) / 2) / (cap - 1)]);
}

}  // namespace

ObjectFrame objectFrame(const SceneObject& target) {
  if (target.kind == SceneObject::Kind::Circle) return {target.center, target.radius};
  const ObjectCircle c = minimumEnclosingCircle(target.outline());
  return {c.center, c.radius};
}

std::vector<GraspContact> graspContacts(const Arm& arm, const Configuration& q,
                                        const SceneObject& target, const ContactOptions& options) {
  return graspContacts(arm, q, target, objectFrame(target), options);
}

std::vector<GraspContact> graspContacts(const Arm& arm, const Configuration& q,
                                        const SceneObject& target, const ObjectFrame& frame,
                                        const ContactOptions& options) {
  Outline outline;
  if (target.kind == SceneObject::Kind::Circle) {
    outline.circle = true;
    outline.center = target.center;
    outline.radius = target.radius;
  } else {
    outline.vertices = target.outline();
    outline.center = frame.reference;  // the enclosing circle, for the inside test
    outline.radius = frame.radius;
  }
  const int n = q.sections();
  std::vector<PlanarPose> tips(static_cast<size_t>(n) + 1);
  planarTips(q, tips.data());
  std::vector<GraspContact> contacts, arc;
  const double spacing = std::max(options.sample_spacing, 1e-5);
  for (int i = 0; i < n; ++i) {
    const double r = arm.section(i).radius;
    const double kappa = q.kappa[i];
    const double s = q.length[i];
    // Samples farther than this from the enclosing circle's centre cannot touch.
    const double reach = frame.radius + r + options.contact_tolerance;
    const int steps = std::max(1, static_cast<int>(std::ceil(s / spacing)));
    const double h = s / steps;
    // Equal steps along a constant-curvature arc: each chord is the previous one turned
    // by kappa h (exact for every kappa, no trigonometry per sample); the last sample is
    // the exact tip.
    const PlanarPose& base = tips[static_cast<size_t>(i)];
    Eigen::Vector2d chord = h * sinc(0.5 * kappa * h) * tangentAt(base.heading + 0.5 * kappa * h);
    const double c = std::cos(kappa * h), sn = std::sin(kappa * h);
    Eigen::Vector2d p = base.point;
    arc.clear();
    // Most of the arm is far from the target: no point of the next block of samples is
    // farther from this one than the block's arc length, so a block that far beyond
    // `reach` is skipped whole.
    constexpr int kBlock = 8;
    int skip_until = -1;
    for (int k = 0; k <= steps; ++k) {
      if (k == steps) p = tips[static_cast<size_t>(i) + 1].point;
      if (k % kBlock == 0) {
        const int last = std::min(steps, k + kBlock - 1);
        if ((p - frame.reference).norm() > reach + (last - k) * h) skip_until = last;
      }
      bool touching = false;
      if (k > skip_until && (p - frame.reference).squaredNorm() <= reach * reach) {
        const Nearest near = nearest(outline, p);
        const double depth = r - near.signed_distance;
        if (depth >= -options.contact_tolerance) {
          arc.push_back({near.point, near.normal, i, depth});
          touching = true;
        } else {
          // The distance to the outline changes by at most the backbone step h per
          // sample: the next samples within this sample's margin cannot touch either.
          const double margin = -options.contact_tolerance - depth;
          const double free_steps = std::floor(margin / h * (1.0 - 1e-9));
          if (free_steps >= 1.0)
            skip_until = std::max(skip_until, k + static_cast<int>(std::min(free_steps, 1e9)));
        }
      }
      if (!touching || k == steps) {
        thinArc(arc, options, &contacts);
        arc.clear();
      }
      p += chord;
      chord = Eigen::Vector2d(c * chord.x() - sn * chord.y(), sn * chord.x() + c * chord.y());
    }
  }
  return contacts;
}

}  // namespace cgrasp
