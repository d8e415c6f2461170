// Cases 1-4 over a whole cell of (kappa1, s1): sound bounds of kappa2 and s2 that let the
// branch and bound exclude a case from the cell (a proof, not a sampling).
#include <algorithm>
#include <cmath>

#include "TangentCases.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp::detail {

// The bounds follow from how far section 1's tip and normal can move over the cell of
// half-widths (hk, hs): |dp1/ds1| = 1 and |dp1/dkappa1| <= s1^2 / 2, so p1 stays within
// rho_p of the centre's; its heading kappa1 s1 moves by at most dtheta, and n1 by at most
// that angle. Then, with w = c - p1 (|w| within d +- rho_p, d at the centre) and u = w / |w|
// (within 2 rho_p / d of the centre's), kappa2 = 2 (w.n1 + sigma r) / (|w|^2 - r^2) is
// bounded term by term in the split described below, then by the mean-value form;
// section 2's end normal is m / |m| with m = n1 - kappa2 w, whose direction moves by at
// most asin(x) <= x / sqrt(1 - x^2), x = rho_m / |m|; its turn delta (n1 to m) by that plus
// dtheta, its chord |T - p1| (T = c + sigma r m / |m|) by rho_p + r times it, and
// s2 = chord / sinc(delta / 2) is monotone in |delta| on [0, 2 pi).
CellProbe probeCell(const Arm& arm, const ObjectCircle& cir, double sigma, double k1c, double s1c,
                    double hk, double hs, double tol) {
  CellProbe probe;
  SectionTwoGeometry geo;
  probe.centre = solveTangentCase(arm, cir, k1c, s1c, sigma, tol, &geo);
  const SectionSpec& sec2 = arm.section(1);
  const double r = cir.radius, k3 = -sigma / r;
  const double s_far = std::abs(s1c) + hs;
  const double dtheta = hk * s_far + hs * std::abs(k1c);
  const double rho_n = std::min(2.0, dtheta);
  const double rho_p = hs + 0.5 * hk * s_far * s_far;
  const double d = (cir.center - geo.p1).norm();
  if (d + rho_p <= r) {  // section 1 ends inside the circle everywhere in the cell
    return probe;
  }
  // kappa2 over the cell (unbounded where section 1 may end on the circle), cut to section 2's
  // range: only points inside it can be feasible, so the bounds below need hold only there.
  double k2_lo = sec2.kappa.min - tol, k2_hi = sec2.kappa.max + tol;
  const bool outside = d - rho_p > r;
  // kappa2 = A + B with u = w / |w|:  A = 2 (u.n1) / (|w| + r) is tame, and
  // B = 2 r sigma (1 + sigma u.n1) / (|w|^2 - r^2) carries the blow-up at the circle with a
  // known sign, so a cell that reaches the circle still bounds kappa2 on one side.
  const double den_hi = (d + rho_p) * (d + rho_p) - r * r;
  const double den_lo = outside ? (d - rho_p) * (d - rho_p) - r * r : 0.0;
  const Eigen::Vector2d u = (cir.center - geo.p1) / d;
  const double un_e = 2.0 * rho_p / d + rho_n;
  const double un_lo = std::max(-1.0, u.dot(geo.n1) - un_e);
  const double un_hi = std::min(1.0, u.dot(geo.n1) + un_e);
  const double y_lo = d - rho_p + r, y_hi = d + rho_p + r;  // |w| + r > 0: d + rho_p > r
  const double a_lo = un_lo >= 0.0 ? 2.0 * un_lo / y_hi : 2.0 * un_lo / std::max(y_lo, 1e-300);
  const double a_hi = un_hi >= 0.0 ? 2.0 * un_hi / std::max(y_lo, 1e-300) : 2.0 * un_hi / y_hi;
  const double z_lo = sigma > 0.0 ? 1.0 + un_lo : 1.0 - un_hi;  // 1 + sigma u.n1 in [0, 2]
  const double z_hi = sigma > 0.0 ? 1.0 + un_hi : 1.0 - un_lo;
  const double b_small = 2.0 * r * std::max(0.0, z_lo) / den_hi;
  const double b_large = den_lo > 0.0 ? 2.0 * r * z_hi / den_lo : kInf;
  double lo = a_lo + (sigma > 0.0 ? b_small : -b_large);
  double hi = a_hi + (sigma > 0.0 ? b_large : -b_small);
  if (outside) {
    // The mean-value form is tighter once cells are small: with t1 section 1's tangent and
    // q = dp1/dkappa1 (|q| <= s1^2 / 2),
    //   dkappa2/ds1 = 2 (w.t1)(kappa2 - kappa1) / D,
    //   dkappa2/dkappa1 = 2 (kappa2 w.q - q.n1 - s1 w.t1) / D,
    // bounded over the cell by the enclosures above (moving p1 along t1 leaves w.n1 alone,
    // which the bounds of the numerator cannot see).
    const Eigen::Vector2d t1(-geo.n1.y(), geo.n1.x());
    const double wt = std::abs((cir.center - geo.p1).dot(t1)) + rho_p + d * rho_n;
    const double k2_abs = std::max(std::abs(lo), std::abs(hi));
    const double k12 = std::max(std::abs(hi - (k1c - hk)), std::abs(lo - (k1c + hk)));
    const double q = 0.5 * s_far * s_far;
    const double grad_s = 2.0 * wt * k12 / den_lo;
    const double grad_k = 2.0 * (k2_abs * (d + rho_p) * q + q + s_far * wt) / den_lo;
    const double spread = grad_s * hs + grad_k * hk;
    lo = std::max(lo, probe.centre.kappa2 - spread);
    hi = std::min(hi, probe.centre.kappa2 + spread);
  }
  k2_lo = std::max(k2_lo, lo);
  k2_hi = std::min(k2_hi, hi);
  if (k2_lo > k2_hi) {
    return probe;
  }
  probe.mask = caseMask(k1c - hk, k1c + hk, k2_lo, k2_hi, k3);
  if (probe.mask == 0u) {
    return probe;
  }
  if (!outside || probe.centre.status < TangentStatus::kNoCase) return probe;
  if (!probe.centre.has_s2) {  // the cell's s2 bound needs the centre's section 2
    const PlanarPose p1{geo.p1, k1c * s1c};
    const Eigen::Vector2d t1(geo.n1.y(), -geo.n1.x()), w = cir.center - geo.p1;
    if (!completeSectionTwo(cir, sigma, p1, t1, geo.n1, w, probe.centre.kappa2, &probe.centre,
                            &geo)) {
      return probe;
    }
  }
  const double k2c = probe.centre.kappa2;
  const double m_norm = geo.m.norm();
  const double dk2 = std::max(std::abs(k2_hi - k2c), std::abs(k2_lo - k2c));
  const double rho_m = rho_n + dk2 * (d + rho_p) + std::abs(k2c) * rho_p;
  if (!(rho_m < 0.9 * m_norm)) return probe;
  const double x = rho_m / m_norm;
  const double alpha = x / std::sqrt(1.0 - x * x);  // >= asin(x), the angle m can turn by
  const double chord_e = rho_p + r * alpha;
  const double chord_lo = std::max(0.0, geo.chord - chord_e), chord_hi = geo.chord + chord_e;
  const double turn_e = dtheta + alpha;
  const Range& s2r = sec2.length;
  // s2 = chord / sinc(|delta| / 2), increasing in |delta| on [0, 2 pi).
  auto meets = [&](double abs_lo, double abs_hi, double s2_lo, double s2_hi) {
    if (s2_lo > s2r.max + tol || s2_hi < s2r.min - tol) return false;
    s2_lo = std::max(s2_lo, chord_lo / sinc(0.5 * abs_lo));
    if (abs_hi < 2.0 * kPi) s2_hi = std::min(s2_hi, chord_hi / sinc(0.5 * abs_hi));
    return s2_lo <= s2r.max + tol && s2_hi >= s2r.min - tol;
  };
  bool possible = true;
  if (k2_lo > 0.0 || k2_hi < 0.0) {
    // kappa2 keeps one sign: |delta| lies in (0, 2 pi) and s2 = |delta| / |kappa2| too. The
    // centre's |delta| moves by at most turn_e; where that leaves (0, 2 pi) the branch wraps
    // to the far end, which becomes a second piece.
    double turn = geo.turn;  // on the centre's side of zero: move it to the cell's side
    if (k2_lo > 0.0 && turn < 0.0) turn += 2.0 * kPi;
    if (k2_hi < 0.0 && turn > 0.0) turn -= 2.0 * kPi;
    const double a = std::abs(turn), two_pi = 2.0 * kPi;
    const double k_min = std::min(std::abs(k2_lo), std::abs(k2_hi));
    const double k_max = std::max(std::abs(k2_lo), std::abs(k2_hi));
    auto piece = [&](double from, double to) { return meets(from, to, from / k_max, to / k_min); };
    const double turn_lo = a - turn_e, turn_hi = a + turn_e;
    possible = piece(std::max(turn_lo, 0.0), std::min(turn_hi, two_pi));
    if (!possible && turn_lo < 0.0) possible = piece(two_pi + turn_lo, two_pi);
    if (!possible && turn_hi > two_pi) possible = piece(0.0, turn_hi - two_pi);
  } else {
    possible = meets(0.0, 2.0 * kPi, 0.0, kInf);  // only s2 >= chord
  }
  if (!possible) {
    probe.mask = 0;
  }
  return probe;
}

}  // namespace cgrasp::detail
