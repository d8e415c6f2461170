// Cases 1-4: a damped Gauss-Newton from a cell centre towards a grasp of one case, for
// the thin feasible sets that cell centres keep missing.
#include <algorithm>
#include <cmath>

#include "TangentCases.h"

namespace cgrasp::detail {

// The residuals: section 2's kappa2 and s2 ranges (aimed slightly inside), and the
// curvature signs of the case (kappa1 and kappa2 pushed to the sign they need,
// |kappa1| <= |kappa2| for an internal C1-C2).
CaseMiss caseMiss(const Arm& arm, double k1, double k3, const TangentCaseSolution& e,
                  int grasp_case, const Eigen::Vector2d& dk2, const Eigen::Vector2d& ds2) {
  CaseMiss miss;
  const Range& kr = arm.section(1).kappa;
  const Range& sr = arm.section(1).length;
  const double w1 = std::max(arm.section(0).kappa.width(), 1e-12);
  const double w2 = std::max(kr.width(), 1e-12), ws = std::max(sr.width(), 1e-12);
  auto add = [&miss](double v, const Eigen::Vector2d& g) {
    miss.value[miss.count] = v;
    miss.grad[miss.count] = g;
    ++miss.count;
  };
  auto range = [&add](double v, const Range& rg, double w, const Eigen::Vector2d& g) {
    const double inset = 1e-3 * w, lo = rg.min + inset, hi = rg.max - inset;
    if (v < lo) add((v - lo) / w, g / w);
    if (v > hi) add((v - hi) / w, g / w);
  };
  const double k2 = e.kappa2, eps1 = 1e-3 * w1, eps2 = 1e-3 * w2;
  range(k2, kr, w2, dk2);
  if (e.has_s2) range(e.s2, sr, ws, ds2);
  const bool external12 = grasp_case <= 2, external23 = grasp_case % 2 == 1;
  const double side3 = k3 > 0.0 ? 1.0 : -1.0;
  const Eigen::Vector2d dk1(1.0, 0.0);
  if (external23 && k2 * side3 > 0.0) add(k2 / w2, dk2 / w2);
  if (!external23 && k2 * side3 < eps2) add((k2 - eps2 * side3) / w2, dk2 / w2);
  const double side2 = k2 >= 0.0 ? 1.0 : -1.0;
  if (external12 && k1 * k2 > 0.0) add(k1 / w1, dk1 / w1);
  if (!external12) {
    if (k1 * side2 < eps1) {
      add((k1 - eps1 * side2) / w1, dk1 / w1);
    } else if (std::abs(k1) > std::abs(k2)) {
      add((std::abs(k1) - std::abs(k2)) / w1, (side2 * dk1 - side2 * dk2) / w1);
    }
  }
  return miss;
}

// Gauss-Newton (damped) on caseMiss from (k1, s1), inside section 1's box: a thin feasible
// set (a sliver between level curves of kappa2 and s2, or along a sign change) that cell
// centres keep missing is reached in a few steps from a nearby centre. Finite differences
// of steps (step_k, step_s); spends `budget`.
bool polishTowardsCase(const Arm& arm, const ObjectCircle& cir, double sigma, int grasp_case,
                       double k1, double s1, double step_k, double step_s, double tol, int* budget,
                       double* out_k1, double* out_s1) {
  const Range& k1r = arm.section(0).kappa;
  const Range& s1r = arm.section(0).length;
  const double k3 = -sigma / cir.radius;
  for (int iter = 0; iter < 8 && *budget >= 3; ++iter) {
    *budget -= 3;
    const TangentCaseSolution e = solveTangentCase(arm, cir, k1, s1, sigma, tol, nullptr, true);
    if (!e.has_s2) return false;
    if (e.status == TangentStatus::kGrasp && e.grasp_case == grasp_case) {
      *out_k1 = k1;
      *out_s1 = s1;
      return true;
    }
    const double dk = k1 + step_k <= k1r.max ? step_k : -step_k;
    const double ds = s1 + step_s <= s1r.max ? step_s : -step_s;
    const TangentCaseSolution ek =
        solveTangentCase(arm, cir, k1 + dk, s1, sigma, tol, nullptr, true);
    const TangentCaseSolution es =
        solveTangentCase(arm, cir, k1, s1 + ds, sigma, tol, nullptr, true);
    if (!ek.has_s2 || !es.has_s2) return false;
    const Eigen::Vector2d dk2((ek.kappa2 - e.kappa2) / dk, (es.kappa2 - e.kappa2) / ds);
    const Eigen::Vector2d ds2((ek.s2 - e.s2) / dk, (es.s2 - e.s2) / ds);
    const CaseMiss miss = caseMiss(arm, k1, k3, e, grasp_case, dk2, ds2);
    if (miss.count == 0) return false;  // in range but for the coupled limits: no direction
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtf = Eigen::Vector2d::Zero();
    for (int i = 0; i < miss.count; ++i) {
      jtj += miss.grad[i] * miss.grad[i].transpose();
      jtf += miss.grad[i] * miss.value[i];
    }
    jtj.diagonal().array() += 1e-9 * jtj.trace() + 1e-300;
    const double det = jtj(0, 0) * jtj(1, 1) - jtj(0, 1) * jtj(1, 0);
    if (!(std::abs(det) > 0.0)) return false;
    const Eigen::Vector2d delta = -Eigen::Vector2d(jtj(1, 1) * jtf.x() - jtj(0, 1) * jtf.y(),
                                                   jtj(0, 0) * jtf.y() - jtj(1, 0) * jtf.x()) /
                                  det;
    if (!delta.allFinite()) return false;
    k1 = std::clamp(k1 + delta.x(), k1r.min, k1r.max);
    s1 = std::clamp(s1 + delta.y(), s1r.min, s1r.max);
  }
  return false;
}
}  // namespace cgrasp::detail
