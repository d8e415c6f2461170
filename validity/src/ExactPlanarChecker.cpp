#include "cgrasp/validity/ExactPlanarChecker.h"

#include <cmath>
#include <limits>

#include "cgrasp/kinematics/InputError.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool insidePolygon(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
        p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x()) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace

ExactPlanarChecker::ExactPlanarChecker(Scene scene) : CollisionChecker(std::move(scene)) {
  if (this->scene().arm.isSpatial()) {
    throw InputError(this->scene().source + ": arm: the exact planar checker needs a planar arm");
  }
  for (const SceneObject& so : this->scene().objects) {
    Object o;
    if (so.kind == SceneObject::Kind::Circle) {
      o.circle = true;
      o.center = so.center;
      o.radius = so.radius;
      o.box.extend(so.center.array() - so.radius);
      o.box.extend(so.center.array() + so.radius);
    } else {
      o.vertices = so.outline();
      for (size_t i = 0; i < o.vertices.size(); ++i) {
        const Eigen::Vector2d& a = o.vertices[i];
        const Eigen::Vector2d& b = o.vertices[(i + 1) % o.vertices.size()];
        o.edges.push_back(Arc::segment(a, b));
        Box2 eb;
        eb.extend(a);
        eb.extend(b);
        o.edge_boxes.push_back(eb);
        o.box.extend(a);
      }
    }
    objects_.push_back(std::move(o));
  }
}

void ExactPlanarChecker::sectionArcs(const Configuration& q, Arc* arcs, Box2* boxes) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d t(0.0, 1.0), n(-1.0, 0.0);
  for (int i = 0; i < q.sections(); ++i) {
    const double kappa = q.kappa[i], s = q.length[i];
    Arc& arc = arcs[i];
    arc.start = p;
    arc.tangent = t;
    arc.normal = n;
    arc.kappa = kappa;
    arc.length = s;
    const double theta = kappa * s;
    const double sn = std::sin(theta), cs = std::cos(theta);
    const Eigen::Vector2d end =
        p + (s * sincFrom(theta, sn)) * t + (s * coscFrom(theta, sn, cs)) * n;
    Box2& box = boxes[i];
    box = Box2();
    if (std::abs(theta) <= kPi) {
      box.extend(p);
      box.extend(end);
      box = box.inflated(s * std::abs(theta) / 8.0);
    } else {
      const Eigen::Vector2d centre = p + n / kappa;
      const double r = 1.0 / std::abs(kappa);
      box.extend(centre.array() - r);
      box.extend(centre.array() + r);
    }
    p = end;
    const Eigen::Vector2d t2 = cs * t + sn * n;
    n = cs * n - sn * t;
    t = t2;
  }
}

double ExactPlanarChecker::objectDistance(const Arc& arc, const Box2& arc_box, const Object& o,
                                          double cutoff) const {
  if (o.circle) return std::max(0.0, distance(arc, o.center) - o.radius);
  // An arc that crosses no edge lies wholly inside or outside: its start decides.
  if (insidePolygon(o.vertices, arc.start)) return 0.0;
  double best = cutoff;
  for (size_t e = 0; e < o.edges.size(); ++e) {
    if (o.edge_boxes[e].distance(arc_box) >= best) continue;
    best = std::min(best, distance(arc, o.edges[e]));
  }
  return best;
}

double ExactPlanarChecker::objectDistance(const Arc& arc, int k) const {
  return objectDistance(arc, arc.bounds(), objects_[static_cast<size_t>(k)], kInf);
}

bool ExactPlanarChecker::collides(const Configuration& q) const {
  const int n = q.sections();
  Arc arcs[kMaxSections];
  Box2 boxes[kMaxSections];
  sectionArcs(q, arcs, boxes);
  for (size_t k = 0; k < objects_.size(); ++k) {
    const Object& o = objects_[k];
    for (int i = 0; i < n; ++i) {
      const double need = required(static_cast<int>(k), i) - kContactTolerance;
      if (!boxes[i].inflated(need).overlaps(o.box)) continue;
      if (objectDistance(arcs[i], boxes[i], o, need) < need) return true;
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need =
          scene().arm.section(i).radius + scene().arm.section(j).radius - kContactTolerance;
      if (!boxes[i].inflated(need).overlaps(boxes[j])) continue;
      if (distance(arcs[i], arcs[j]) < need) return true;
    }
  }
  return false;
}

Margins ExactPlanarChecker::margins(const Configuration& q) const {
  const int n = q.sections();
  Arc arcs[kMaxSections];
  Box2 boxes[kMaxSections];
  sectionArcs(q, arcs, boxes);
  Margins m{kInf, kInf, kInf};
  const int target = scene().targetIndex();
  for (size_t k = 0; k < objects_.size(); ++k) {
    const Object& o = objects_[k];
    double& best = static_cast<int>(k) == target ? m.target : m.objects;
    for (int i = 0; i < n; ++i) {
      const double need = required(static_cast<int>(k), i);
      if (boxes[i].distance(o.box) - need >= best) continue;
      best = std::min(best, objectDistance(arcs[i], boxes[i], o, best + need) - need);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need = scene().arm.section(i).radius + scene().arm.section(j).radius;
      if (boxes[i].distance(boxes[j]) - need >= m.self) continue;
      m.self = std::min(m.self, distance(arcs[i], arcs[j]) - need);
    }
  }
  return m;
}

void ExactPlanarChecker::evaluate(const Configuration& q, Evaluation* out) const {
  const int n = q.sections();
  Arc arcs[kMaxSections];
  Box2 boxes[kMaxSections];
  sectionArcs(q, arcs, boxes);
  out->hit_objects.clear();
  out->limits = !withinLimits(q);
  out->self = false;
  double margin = kInf;
  for (size_t k = 0; k < objects_.size(); ++k) {
    double object_margin = kInf;
    for (int i = 0; i < n; ++i) {
      const double need = required(static_cast<int>(k), i);
      object_margin =
          std::min(object_margin, objectDistance(arcs[i], boxes[i], objects_[k], kInf) - need);
    }
    if (object_margin < -kContactTolerance) out->hit_objects.push_back(static_cast<int>(k));
    margin = std::min(margin, object_margin);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need = scene().arm.section(i).radius + scene().arm.section(j).radius;
      const double self_margin = distance(arcs[i], arcs[j]) - need;
      if (self_margin < -kContactTolerance) out->self = true;
      margin = std::min(margin, self_margin);
    }
  }
  out->clearance = margin;
  out->valid = !out->limits && !out->self && out->hit_objects.empty();
}

}  // namespace cgrasp
