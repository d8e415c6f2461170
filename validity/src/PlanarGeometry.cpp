#include "cgrasp/validity/PlanarGeometry.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// atan(z)/z, exact through z = 0.
double atanc(double z) {
  if (std::abs(z) < 1e-4) {
    const double z2 = z * z;
    return 1.0 - z2 / 3.0 * (1.0 - 0.6 * z2);
  }
  return std::atan(z) / z;
}

/// Roots of a t^2 + b t + c, the discriminant clamped at 0 so that a tangency (or a near
/// miss) still yields its closest point; a root at infinity (a = 0) is dropped.
int quadraticRoots(double a, double b, double c, double* roots) {
  const double disc = std::max(0.0, b * b - 4.0 * a * c);
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  int n = 0;
  if (q != 0.0) roots[n++] = c / q;
  if (a != 0.0) roots[n++] = q / a;
  if (n == 0) roots[n++] = 0.0;
  return n;
}

/// Distances to the points of `x` whose normal is parallel to the unit vector w, measured
/// to `other`: the interior halves of the common normals.
double commonNormalCandidates(const Arc& x, const Arc& other, const Eigen::Vector2d& w,
                              double best) {
  const double theta_total = x.kappa * x.length;
  // Points 2 pi apart coincide: one turn holds every candidate of an arc that winds more.
  const double lo = std::min(0.0, theta_total);
  const double hi = std::min(std::max(0.0, theta_total), lo + 2.0 * kPi);
  if (!(hi > lo)) return best;  // no turn: the endpoints already cover a straight arc
  // The normal at turn theta is cos(theta) N - sin(theta) T.
  const double theta0 = std::atan2(-w.dot(x.tangent), w.dot(x.normal));
  for (double theta = theta0 + kPi * std::ceil((lo - theta0) / kPi); theta <= hi; theta += kPi) {
    const double u = std::clamp(theta / x.kappa, 0.0, x.length);
    best = std::min(best, distance(other, x.pointAt(u)));
  }
  return best;
}

}  // namespace

Arc Arc::fromHeading(const Eigen::Vector2d& start, double psi, double kappa, double length) {
  Arc arc;
  arc.start = start;
  arc.tangent = {-std::sin(psi), std::cos(psi)};
  arc.normal = perp(arc.tangent);
  arc.kappa = kappa;
  arc.length = length;
  return arc;
}

Arc Arc::segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Arc arc;
  arc.start = a;
  const Eigen::Vector2d d = b - a;
  arc.length = d.norm();
  if (arc.length > 0.0) arc.tangent = d / arc.length;
  arc.normal = perp(arc.tangent);
  arc.kappa = 0.0;
  return arc;
}

Eigen::Vector2d Arc::pointAt(double u) const {
  const double theta = kappa * u;
  const double s = std::sin(theta), c = std::cos(theta);
  return start + (u * sincFrom(theta, s)) * tangent + (u * coscFrom(theta, s, c)) * normal;
}

Eigen::Vector2d Arc::tangentAt(double u) const {
  const double theta = kappa * u;
  return std::cos(theta) * tangent + std::sin(theta) * normal;
}

Box2 Arc::bounds() const {
  const double theta = kappa * length;
  Box2 box;
  if (std::abs(theta) <= kPi) {
    // A turn of at most pi stays within its sagitta of the chord; the sagitta
    // (s/2) cosc(theta/2) is at most s |theta| / 8.
    box.extend(start);
    box.extend(end());
    return box.inflated(length * std::abs(theta) / 8.0);
  }
  const Eigen::Vector2d centre = start + normal / kappa;
  const double r = 1.0 / std::abs(kappa);
  box.extend(centre.array() - r);
  box.extend(centre.array() + r);
  return box;
}

double closestParameter(const Arc& arc, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - arc.start;
  const double a = d.dot(arc.tangent), b = d.dot(arc.normal);
  const double x = 1.0 - arc.kappa * b;
  const double y = arc.kappa * a;
  // theta = atan2(y, x) is the turn to the point of the full circle nearest to q. For x > 0
  // it is written as (a/x) atan(z)/z so that u stays exact as kappa -> 0; x <= 0 needs
  // |kappa b| >= 1, so kappa is far from 0 there.
  const double u0 = x > 0.0 ? (a / x) * atanc(y / x) : std::atan2(y, x) / arc.kappa;
  if (u0 >= 0.0 && u0 <= arc.length) return u0;
  const double period = 2.0 * kPi / std::max(std::abs(arc.kappa), 1e-300);
  const double alt = u0 < 0.0 ? u0 + period : u0 - period;
  if (alt >= 0.0 && alt <= arc.length) return alt;
  // The distance is unimodal around the circle: off the nearest point, an endpoint wins.
  return (q - arc.start).squaredNorm() <= (q - arc.end()).squaredNorm() ? 0.0 : arc.length;
}

double distance(const Arc& arc, const Eigen::Vector2d& q) {
  return (q - arc.pointAt(closestParameter(arc, q))).norm();
}

double distance(const Arc& a, const Arc& b) {
  double best = std::min(
      {distance(a, b.start), distance(a, b.end()), distance(b, a.start), distance(b, a.end())});
  // W is kappa_a kappa_b (c_b - c_a): the line of centres, finite for every curvature.
  const Eigen::Vector2d w =
      a.kappa * b.kappa * (b.start - a.start) + a.kappa * b.normal - b.kappa * a.normal;
  const double w2 = w.squaredNorm();
  if (w2 > 0.0) {
    const Eigen::Vector2d unit = w / std::sqrt(w2);
    best = commonNormalCandidates(a, b, unit, best);
    best = commonNormalCandidates(b, a, unit, best);
  }
  // Crossings: points on circle a along a line that passes through the intersections. Any
  // point X gives the upper bound d(a, X) + d(b, X), which is 0 at a true crossing.
  double roots[2];
  int n = 0;
  Eigen::Vector2d origin, dir;
  auto onCircle = [](const Arc& arc, const Eigen::Vector2d& origin_rel, const Eigen::Vector2d& d,
                     double* r) {
    // Circle of `arc` through its start: kappa |X|^2 - 2 X . N = 0, X relative to its start.
    return quadraticRoots(
        arc.kappa * d.squaredNorm(), 2.0 * (arc.kappa * origin_rel.dot(d) - d.dot(arc.normal)),
        arc.kappa * origin_rel.squaredNorm() - 2.0 * origin_rel.dot(arc.normal), r);
  };
  const Arc* circle = &a;
  if (b.kappa == 0.0 || a.kappa == 0.0) {
    // One of them is a segment: its line against the other's circle (both straight: the
    // lines' intersection), continuous with the radical line below.
    const Arc& line = b.kappa == 0.0 ? b : a;
    circle = b.kappa == 0.0 ? &a : &b;
    origin = line.start;
    dir = line.tangent;
  } else if (w2 > 0.0) {
    // Radical line X . W + h = 0 (origin at a's start), from kappa_b F_a - kappa_a F_b = 0.
    const Eigen::Vector2d pb = b.start - a.start;
    const double h = -0.5 * a.kappa * b.kappa * pb.squaredNorm() - a.kappa * pb.dot(b.normal);
    origin = a.start - (h / w2) * w;
    dir = perp(w) / std::sqrt(w2);
  } else {
    return best;  // concentric: an endpoint of one lies on the other if they overlap
  }
  n = onCircle(*circle, origin - circle->start, dir, roots);
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d x = origin + roots[k] * dir;
    best = std::min(best, distance(a, x) + distance(b, x));
  }
  return best;
}

}  // namespace cgrasp
