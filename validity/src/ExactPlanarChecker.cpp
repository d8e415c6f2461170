#include "cgrasp/validity/ExactPlanarChecker.h"

#include <cmath>
#include <limits>

#include "cgrasp/common/InputError.h"

namespace cgrasp {

struct ExactPlanarChecker::Object {
  bool circle = false;
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  std::vector<Eigen::Vector2d> vertices;  // counter-clockwise
  std::vector<Box2> edge_boxes;
  Box2 box;
};

namespace {

/// One section's arc with everything the boolean tests reuse: its end, the cosine of its
/// turn theta = kappa s and s sinc(theta), from one sincos. Every test below is exact and
/// continuous through kappa = 0 (no division by kappa, no branch on it).
struct SectionGeometry {
  Eigen::Vector2d p0, t, n, p1;
  double kappa = 0.0, length = 0.0;
  double turn = 0.0;      // theta = kappa s
  double cos_turn = 1.0;  // cos theta
  double sinc_len = 0.0;  // s sinc(theta) = sin(theta) / kappa
  Box2 box;               // tight box of the backbone arc
};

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

/// True when q, in the arc's start frame (a along T, b along N), projects onto the arc: the
/// turn atan2(kappa a, 1 - kappa b) to the point of the full circle nearest to q lies in
/// [0, theta] (signed). Both sector conditions are the sines of the turns involved divided
/// by kappa: a (from kappa a) and (1 - kappa b) s sinc(theta) - a cos(theta) (the cross
/// product of the point's direction with the end direction), so they stay exact at kappa = 0
/// (where they read 0 <= a <= s).
bool projectsOnArc(const SectionGeometry& g, double a, double b) {
  const double abs_turn = std::abs(g.turn);
  if (abs_turn >= 2.0 * kPi) return true;  // the arc is the whole circle
  const double cross = (1.0 - g.kappa * b) * g.sinc_len - a * g.cos_turn;
  return abs_turn <= kPi ? (a >= 0.0 && cross >= 0.0) : (a >= 0.0 || cross >= 0.0);
}

/// Distance from q to the full circle (or line) of the arc, from its start-frame
/// coordinates: |kappa (a^2 + b^2) - 2 b| / (1 + |kappa (q - centre)|).
double circleDistance(const SectionGeometry& g, double a, double b) {
  const double ka = g.kappa * a, x = 1.0 - g.kappa * b;
  return std::abs(g.kappa * (a * a + b * b) - 2.0 * b) / (1.0 + std::sqrt(ka * ka + x * x));
}

/// Exact: is the distance from q to the arc below r? No trigonometry.
bool pointNear(const SectionGeometry& g, const Eigen::Vector2d& q, double r) {
  const double r2 = r * r;
  if ((q - g.p0).squaredNorm() < r2 || (q - g.p1).squaredNorm() < r2) return true;
  const Eigen::Vector2d d = q - g.p0;
  const double a = d.dot(g.t), b = d.dot(g.n);
  // Off the arc's sector the nearest point of the arc is an endpoint (already tested).
  return projectsOnArc(g, a, b) && circleDistance(g, a, b) < r;
}

/// Exact distance from q to the arc, without trigonometry.
double pointDistance(const SectionGeometry& g, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - g.p0;
  const double a = d.dot(g.t), b = d.dot(g.n);
  if (projectsOnArc(g, a, b)) return circleDistance(g, a, b);
  return std::sqrt(std::min(d.squaredNorm(), (q - g.p1).squaredNorm()));
}

double pointSegmentSquared(const Eigen::Vector2d& q, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& d, double len2) {
  const double t = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (q - (a + t * d)).squaredNorm();
}

/// The distance from the arc to the segment [a, b]: the smallest of a finite candidate set
/// of true distances (arc endpoints to the segment, segment endpoints to the arc, 0 at a
/// crossing, and the arc points whose tangent is parallel to the segment, the common
/// normals), tested cheapest first. Only the common normals need trigonometry (one atan2
/// and a sincos each), and only when the arc's full circle comes near the segment's line.
///
/// `boolean` (a compile-time choice: this is the checker's hot path) asks whether the
/// distance is below r: the result is below r exactly when the distance is, and the search
/// stops at the first candidate below r (the segment's ends are tested only where `test_a`
/// / `test_b`: a polygon's vertices are tested once, as points). Otherwise the result is
/// the exact distance (r, test_a and test_b unused).
template <bool boolean>
double segmentDistanceTo(const SectionGeometry& g, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b, double r, bool test_a, bool test_b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double best2 =
      std::min(pointSegmentSquared(g.p0, a, d, len2), pointSegmentSquared(g.p1, a, d, len2));
  double best = kInf;
  if constexpr (boolean) {
    if (best2 < r * r || (test_a && pointNear(g, a, r)) || (test_b && pointNear(g, b, r)))
      return 0.0;
  } else {
    best = std::min({std::sqrt(best2), pointDistance(g, a), pointDistance(g, b)});
  }
  const double len = std::sqrt(len2);
  if (!(len > 0.0) || best == 0.0) return best;
  const Eigen::Vector2d u = d / len, m(-u.y(), u.x());
  // The full circle within the bound of the line: |m.(centre - a)| - 1/|kappa| < bound,
  // times |kappa|; beyond it no crossing or common normal can do better.
  const double bound = boolean ? r : best;
  const double h0 = m.dot(g.p0 - a);
  if (!(std::abs(g.kappa * h0 + m.dot(g.n)) < 1.0 + bound * std::abs(g.kappa))) return best;
  // Crossings: the line a + t u meets the circle kappa |X|^2 - 2 X.N = 0 (X from p0).
  const Eigen::Vector2d e = a - g.p0;
  const double qa = g.kappa, qb = 2.0 * (g.kappa * e.dot(u) - u.dot(g.n));
  const double qc = g.kappa * e.squaredNorm() - 2.0 * e.dot(g.n);
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc >= 0.0) {
    const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
    double roots[2];
    int count = 0;
    if (q != 0.0) roots[count++] = qc / q;
    if (qa != 0.0) roots[count++] = q / qa;
    for (int k = 0; k < count; ++k) {
      const double t = roots[k];
      if (t < 0.0 || t > len) continue;
      const Eigen::Vector2d x = e + t * u;
      if (projectsOnArc(g, x.dot(g.t), x.dot(g.n))) return 0.0;
    }
  }
  // Common normals: the arc's normal at turn phi is cos(phi) N - sin(phi) T; it is
  // parallel to m at phi0 + j pi. Points 2 pi apart coincide, so one turn of an arc that
  // winds more often holds every candidate (the loop never runs with the curvature).
  const double lo = std::min(0.0, g.turn), hi = std::min(std::max(0.0, g.turn), lo + 2.0 * kPi);
  if (!(hi > lo)) return best;  // straight: the endpoints decided
  const double phi0 = std::atan2(-m.dot(g.t), m.dot(g.n));
  for (double phi = phi0 + kPi * std::ceil((lo - phi0) / kPi); phi <= hi; phi += kPi) {
    const double w = std::clamp(phi / g.kappa, 0.0, g.length);
    const double th = g.kappa * w;
    const double sn = std::sin(th), cs = std::cos(th);
    const Eigen::Vector2d x =
        g.p0 + (w * sincFrom(th, sn)) * g.t + (w * coscFrom(th, sn, cs)) * g.n;
    best = std::min(best, std::sqrt(pointSegmentSquared(x, a, d, len2)));
    if constexpr (boolean) {
      if (best < r) return best;
    }
  }
  return best;
}

/// Exact distance from the arc to the segment [a, b].
double segmentDistance(const SectionGeometry& g, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  return segmentDistanceTo<false>(g, a, b, kInf, true, true);
}

/// True when the distance from the arc to the segment [a, b] is below r (r > 0).
bool segmentNear(const SectionGeometry& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 double r, bool test_a, bool test_b) {
  return segmentDistanceTo<true>(g, a, b, r, test_a, test_b) < r;
}

/// The geometry of one arc, as sectionGeometry computes it for a configuration.
SectionGeometry arcGeometry(const Arc& arc);

/// The sections of q with their tight boxes: the endpoints plus each axis-extreme point of
/// the circle that lies on the arc. A tiny turn keeps the chord box grown by the sagitta
/// bound s |theta| / 8 instead (the extreme points' formula divides by kappa there).
void fillGeometry(const Eigen::Vector2d& p, const Eigen::Vector2d& t, const Eigen::Vector2d& n,
                  double kappa, double s, double sn, double cs, SectionGeometry* out) {
  SectionGeometry& g = *out;
  const double theta = kappa * s;
  const double sc = sincFrom(theta, sn);
  g.p0 = p;
  g.t = t;
  g.n = n;
  g.kappa = kappa;
  g.length = s;
  g.turn = theta;
  g.cos_turn = cs;
  g.sinc_len = s * sc;
  g.p1 = p + g.sinc_len * t + (s * coscFrom(theta, sn, cs)) * n;
  Box2& box = g.box;
  box = Box2();
  box.extend(g.p0);
  box.extend(g.p1);
  const double abs_turn = std::abs(theta);
  if (abs_turn < 1e-3) {
    box = box.inflated(s * abs_turn / 8.0);
    return;
  }
  // The circle's extreme point in direction e has normal -sgn(kappa) e; it lies on the arc
  // when that normal's turn phi from N is within [0, theta] (signed): cos(phi) = -sgn e.N,
  // sgn sin(phi) = e.T. Its coordinate along e is e.p0 + (1 + sgn e.N) / |kappa|.
  const double sgn = kappa > 0.0 ? 1.0 : -1.0, inv = 1.0 / std::abs(kappa);
  for (int axis = 0; axis < 2; ++axis) {
    for (double dir : {1.0, -1.0}) {
      const double en = dir * n[axis], et = dir * t[axis];
      const double cross_scaled = -en * sn - et * cs;  // sgn * (cos(phi) sin(theta) - ...)
      const bool on =
          abs_turn >= 2.0 * kPi || (abs_turn <= kPi ? (et >= 0.0 && cross_scaled >= 0.0)
                                                    : (et >= 0.0 || cross_scaled >= 0.0));
      if (!on) continue;
      const double extreme = dir * p[axis] + (1.0 + sgn * en) * inv;
      if (dir > 0.0) {
        box.hi[axis] = std::max(box.hi[axis], extreme);
      } else {
        box.lo[axis] = std::min(box.lo[axis], -extreme);
      }
    }
  }
  box = box.inflated(1e-12 * (1.0 + s));
}

void sectionGeometry(const Configuration& q, SectionGeometry* out) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  Eigen::Vector2d t(0.0, 1.0), n(-1.0, 0.0);
  for (int i = 0; i < q.sections(); ++i) {
    const double theta = q.kappa[i] * q.length[i];
    const double sn = std::sin(theta), cs = std::cos(theta);
    fillGeometry(p, t, n, q.kappa[i], q.length[i], sn, cs, &out[i]);
    p = out[i].p1;
    const Eigen::Vector2d t2 = cs * t + sn * n;
    n = cs * n - sn * t;
    t = t2;
  }
}

SectionGeometry arcGeometry(const Arc& arc) {
  const double theta = arc.kappa * arc.length;
  SectionGeometry g;
  fillGeometry(arc.start, arc.tangent, arc.normal, arc.kappa, arc.length, std::sin(theta),
               std::cos(theta), &g);
  return g;
}

/// Exact: is the distance from the arc to the solid polygon below r (r > 0)?
bool polygonNear(const SectionGeometry& g, const std::vector<Eigen::Vector2d>& vertices,
                 const std::vector<Box2>& edge_boxes, double r) {
  // Any vertex within r, then the arc inside the outline (an arc that crosses no edge lies
  // wholly inside or outside: its start decides), then each edge's remaining candidates.
  const Box2 reach = g.box.inflated(r);
  const size_t nv = vertices.size();
  for (const Eigen::Vector2d& v : vertices) {
    if (v.x() < reach.lo.x() || v.x() > reach.hi.x() || v.y() < reach.lo.y() ||
        v.y() > reach.hi.y())
      continue;
    if (pointNear(g, v, r)) return true;
  }
  if (insidePolygon(vertices, g.p0)) return true;
  for (size_t e = 0; e < nv; ++e) {
    if (!edge_boxes[e].overlaps(reach)) continue;
    if (segmentNear(g, vertices[e], vertices[(e + 1) % nv], r, false, false)) return true;
  }
  return false;
}

Arc toArc(const SectionGeometry& g) {
  Arc arc;
  arc.start = g.p0;
  arc.tangent = g.t;
  arc.normal = g.n;
  arc.kappa = g.kappa;
  arc.length = g.length;
  return arc;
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
        Box2 eb;
        eb.extend(a);
        eb.extend(b);
        o.edge_boxes.push_back(eb);
        o.box.extend(a);
      }
    }
    objects_.push_back(std::move(o));
  }
  target_ = this->scene().targetIndex();
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t k = 0; k < objects_.size(); ++k) {
      if (objects_[k].circle == (pass == 0)) order_.push_back(static_cast<int>(k));
    }
  }
}

ExactPlanarChecker::~ExactPlanarChecker() = default;

void ExactPlanarChecker::sectionArcs(const Configuration& q, Arc* arcs, Box2* boxes) {
  SectionGeometry g[kMaxSections];
  sectionGeometry(q, g);
  for (int i = 0; i < q.sections(); ++i) {
    arcs[i] = toArc(g[i]);
    boxes[i] = g[i].box;
  }
}

namespace {
/// Exact distance from a section to an object when below `cutoff`; otherwise some value
/// >= cutoff. (A template so that it needs no name for the checker's private Object.)
template <class Object>
double sectionObjectDistance(const SectionGeometry& g, const Object& o, double cutoff) {
  if (o.circle) return std::max(0.0, pointDistance(g, o.center) - o.radius);
  // An arc that crosses no edge lies wholly inside or outside: its start decides.
  if (insidePolygon(o.vertices, g.p0)) return 0.0;
  double best = cutoff;
  const size_t nv = o.vertices.size();
  for (size_t e = 0; e < nv; ++e) {
    if (o.edge_boxes[e].distance(g.box) >= best) continue;
    best = std::min(best, segmentDistance(g, o.vertices[e], o.vertices[(e + 1) % nv]));
  }
  return best;
}

}  // namespace

double ExactPlanarChecker::objectDistance(const Arc& arc, int k) const {
  return sectionObjectDistance(arcGeometry(arc), objects_[static_cast<size_t>(k)], kInf);
}

bool ExactPlanarChecker::collides(const Configuration& q) const {
  const int n = q.sections();
  SectionGeometry g[kMaxSections];
  sectionGeometry(q, g);
  // Every test is exact, so the order only decides how soon a colliding configuration is
  // recognised: circles, then polygons, then self-collision, the target last.
  auto objectHit = [&](int k) {
    const Object& o = objects_[static_cast<size_t>(k)];
    for (int i = 0; i < n; ++i) {
      // The distance to a solid outline is >= 0: a non-positive allowance never collides.
      const double need = required(k, i) - kContactTolerance;
      if (!(need > 0.0) || !g[i].box.inflated(need).overlaps(o.box)) continue;
      if (o.circle ? pointNear(g[i], o.center, o.radius + need)
                   : polygonNear(g[i], o.vertices, o.edge_boxes, need))
        return true;
    }
    return false;
  };
  const int target = target_;
  for (int k : order_) {
    if (k != target && objectHit(k)) return true;
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need =
          scene().arm.section(i).radius + scene().arm.section(j).radius - kContactTolerance;
      if (!g[i].box.inflated(need).overlaps(g[j].box)) continue;
      if (distance(toArc(g[i]), toArc(g[j])) < need) return true;
    }
  }
  return target >= 0 && objectHit(target);
}

Margins ExactPlanarChecker::margins(const Configuration& q) const {
  return cappedMargins(q, Margins{kInf, kInf, kInf});
}

Margins ExactPlanarChecker::cappedMargins(const Configuration& q, const Margins& cap) const {
  const int n = q.sections();
  SectionGeometry g[kMaxSections];
  sectionGeometry(q, g);
  // Each component starts at its cap and only ever decreases to an exact distance below
  // it: every skip below compares a lower bound (box distance) with the current value.
  Margins m = cap;
  for (size_t k = 0; k < objects_.size(); ++k) {
    const Object& o = objects_[k];
    double& best = static_cast<int>(k) == target_ ? m.target : m.objects;
    for (int i = 0; i < n; ++i) {
      const double need = required(static_cast<int>(k), i);
      if (g[i].box.distance(o.box) - need >= best) continue;
      // At or beyond the cutoff the value is only known to be that far: keep `best` then,
      // rather than rounding cutoff - need back below it.
      const double cutoff = best + need;
      const double d = sectionObjectDistance(g[i], o, cutoff);
      if (d < cutoff) best = std::min(best, d - need);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need = scene().arm.section(i).radius + scene().arm.section(j).radius;
      if (g[i].box.distance(g[j].box) - need >= m.self) continue;
      m.self = std::min(m.self, distance(toArc(g[i]), toArc(g[j])) - need);
    }
  }
  return m;
}

void ExactPlanarChecker::evaluate(const Configuration& q, Evaluation* out) const {
  if (judgeWithoutGeometry(q, out)) return;
  const int n = q.sections();
  SectionGeometry g[kMaxSections];
  sectionGeometry(q, g);
  out->hit_objects.clear();
  out->limits = !withinLimits(q);
  out->self = false;
  double margin = kInf;
  for (size_t k = 0; k < objects_.size(); ++k) {
    double object_margin = kInf;
    for (int i = 0; i < n; ++i) {
      const double need = required(static_cast<int>(k), i);
      object_margin =
          std::min(object_margin, sectionObjectDistance(g[i], objects_[k], kInf) - need);
    }
    if (object_margin < -kContactTolerance) out->hit_objects.push_back(static_cast<int>(k));
    margin = std::min(margin, object_margin);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i + 2; j < n; ++j) {
      const double need = scene().arm.section(i).radius + scene().arm.section(j).radius;
      const double self_margin = distance(toArc(g[i]), toArc(g[j])) - need;
      if (self_margin < -kContactTolerance) out->self = true;
      margin = std::min(margin, self_margin);
    }
  }
  out->clearance = margin;
  out->valid = !out->limits && !out->self && out->hit_objects.empty();
}

}  // namespace cgrasp
