// Cases 1-4 at one (kappa1, s1): sections 2 and 3 in closed form and which case the
// curvature signs make it, the exact evaluation that the cell bounds and families build on.
#include <algorithm>
#include <cmath>

#include "TangentCases.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp::detail {

TangentCaseSolution solveTangentCase(const Arm& arm, const ObjectCircle& cir, double k1, double s1,
                                     double sigma, double tol, SectionTwoGeometry* geometry,
                                     bool need_s2) {
  TangentCaseSolution e;
  // Section 1's tip from one sincos: p1 = s1 (sinc(theta) T0 + cosc(theta) N0) with
  // T0 = (0, 1), N0 = (-1, 0), and its heading theta = kappa1 s1.
  const double theta = k1 * s1;
  const double sn = std::sin(theta), cs = std::cos(theta);
  const double sc = sincFrom(theta, sn);
  const double cc = coscFrom(theta, sn, cs);
  PlanarPose p1;
  p1.point = {-s1 * cc, s1 * sc};
  p1.heading = theta;
  const Eigen::Vector2d t1(-sn, cs), n1(-cs, -sn);
  Eigen::Vector2d w;
  if (geometry != nullptr) {
    geometry->p1 = p1.point;
    geometry->n1 = n1;
  }
  if (!tangentCurvature(p1.point, n1, cir.center, cir.radius, sigma, &e.kappa2, &w)) return e;
  const double k2 = e.kappa2, k3 = -sigma / cir.radius;
  const bool external12 = k1 * k2 <= 0.0, external23 = k2 * k3 <= 0.0;
  const bool no_case = !external12 && std::abs(k1) > std::abs(k2);  // C2 contains C1
  const SectionSpec& sec2 = arm.section(1);
  const bool kappa_ok = sec2.kappa.contains(k2, tol);
  // Section 2's end (one atan2 and a square root) only where it can matter.
  if (need_s2 || (!no_case && kappa_ok)) {
    if (!completeSectionTwo(cir, sigma, p1, t1, n1, w, k2, &e, geometry)) return e;
  }
  e.status = TangentStatus::kNoCase;
  if (no_case) return e;
  e.grasp_case = external12 ? (external23 ? 1 : 2) : (external23 ? 3 : 4);
  e.status = TangentStatus::kKappa2OutOfRange;
  if (!kappa_ok) return e;
  e.status = TangentStatus::kLength2OutOfRange;
  if (!sec2.length.contains(e.s2, tol)) return e;
  e.status = TangentStatus::kCoupledLimits;
  if (!arm.section(0).admits(k1, s1, tol) || !sec2.admits(k2, e.s2, tol)) return e;
  e.status = TangentStatus::kGrasp;
  return e;
}

bool completeSectionTwo(const ObjectCircle& cir, double sigma, const PlanarPose& p1,
                        const Eigen::Vector2d& t1, const Eigen::Vector2d& n1,
                        const Eigen::Vector2d& w, double k2, TangentCaseSolution* solution,
                        SectionTwoGeometry* geometry) {
  PlanarPose p2;
  if (!completeArc(p1, t1, n1, w, k2, cir.center, cir.radius, sigma, &solution->s2, &p2)) {
    return false;
  }
  solution->has_s2 = true;
  if (geometry != nullptr) {
    geometry->m = n1 - k2 * w;
    geometry->turn = p2.heading - p1.heading;
    geometry->chord = (p2.point - p1.point).norm();
  }
  return true;
}

// C1-C2 is external iff kappa1 kappa2 <= 0, internal needs 0 < kappa1/kappa2 and
// |kappa1| <= |kappa2|; C2-C3 is external iff kappa2 kappa3 <= 0 (a straight section 2
// is external to both).
unsigned caseMask(double k1_lo, double k1_hi, double k2_lo, double k2_hi, double k3) {
  unsigned mask = 0;
  auto add = [&mask](bool external12, bool external23) {
    mask |= 1u << (external12 ? (external23 ? 0 : 1) : (external23 ? 2 : 3));
  };
  if (k2_lo <= 0.0 && k2_hi >= 0.0) add(true, true);
  if (k2_hi > 0.0) {
    const bool external23 = k3 < 0.0;
    if (k1_lo <= 0.0) add(true, external23);
    if (k1_hi > 0.0 && std::max(k1_lo, 0.0) <= k2_hi) add(false, external23);
  }
  if (k2_lo < 0.0) {
    const bool external23 = k3 > 0.0;
    if (k1_hi >= 0.0) add(true, external23);
    if (k1_lo < 0.0 && std::min(k1_hi, 0.0) >= k2_lo) add(false, external23);
  }
  return mask;
}

}  // namespace cgrasp::detail
