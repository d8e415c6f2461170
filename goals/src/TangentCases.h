// Cases 1-4 (section 3 on the object circle, section 2 tangent to it), private to
// goals/src: the closed-form solution at one (kappa1, s1), the sound bounds over a cell
// of them, the local search towards a case, and the family over (kappa1, s1, s3).
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include "GraspCaseSupport.h"

namespace cgrasp::detail {

/// How far a (kappa1, s1) gets towards a grasp, in order: each status passes every check
/// of the ones before it.
enum class TangentStatus {
  kEndsInside,         ///< section 1 ends on or inside the object circle
  kNoCase,             ///< C2 contains C1: no case has this tangency pattern
  kKappa2OutOfRange,   ///< in a case, but kappa2 is outside section 2's range
  kLength2OutOfRange,  ///< kappa2 fits, s2 is outside section 2's range
  kCoupledLimits,      ///< in range, but a coupled kappa-length limit excludes it
  kGrasp,              ///< a grasp of grasp_case (for any s3 in the wrap interval)
};

/// Sections 2 (and 3) that follow from section 1 of (kappa1, s1) and the wrap direction.
struct TangentCaseSolution {
  TangentStatus status = TangentStatus::kEndsInside;
  int grasp_case = 0;
  double kappa2 = 0.0, s2 = 0.0;
  bool has_s2 = false;  ///< s2 computed (always where kappa2 fits, or when asked for)
};

/// Where section 1 of (kappa1, s1) ends and what section 2 does from there, kept for the
/// cell bounds: section 1's tip, its normal, m = n1 - kappa2 w (w = c - p1; section 2's end
/// normal is m / |m|), section 2's turn delta (the angle from n1 to that normal) and chord.
struct SectionTwoGeometry {
  Eigen::Vector2d p1 = Eigen::Vector2d::Zero(), n1 = Eigen::Vector2d::Zero();
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  double turn = 0.0, chord = 0.0;
};

/// Sections 2-3 from section 1 of (k1, s1) on wrap sign sigma (section 3 on `cir` with
/// kappa3 = -sigma / r). s2 is computed where kappa2 fits, or always with `need_s2`;
/// `geometry`, when given, receives what the cell bounds need.
TangentCaseSolution solveTangentCase(const Arm& arm, const ObjectCircle& cir, double k1, double s1,
                                     double sigma, double tol,
                                     SectionTwoGeometry* geometry = nullptr, bool need_s2 = false);

/// Section 2 from section 1's end pose p1 (tangent t1, normal n1, w = c - p1) with curvature
/// k2: sets solution->s2 and has_s2 and, when given, geometry's m, turn and chord. False
/// when section 2's circle is concentric with `cir`.
bool completeSectionTwo(const ObjectCircle& cir, double sigma, const PlanarPose& p1,
                        const Eigen::Vector2d& t1, const Eigen::Vector2d& n1,
                        const Eigen::Vector2d& w, double k2, TangentCaseSolution* solution,
                        SectionTwoGeometry* geometry);

/// The cases (bit c - 1 for case c) that the sign pattern allows somewhere in a cell whose
/// kappa1 lies in [k1_lo, k1_hi] and kappa2 in [k2_lo, k2_hi]; kappa3 = k3 is fixed.
unsigned caseMask(double k1_lo, double k1_hi, double k2_lo, double k2_hi, double k3);

/// One cell of (kappa1, s1): the exact solution at its centre and the cases the whole
/// cell may hold, from sound bounds of kappa2 and s2 over it.
struct CellProbe {
  TangentCaseSolution centre;
  unsigned mask = 0;
};

/// The cell of centre (k1c, s1c) and half-widths (hk, hs) on wrap sign sigma.
CellProbe probeCell(const Arm& arm, const ObjectCircle& cir, double sigma, double k1c, double s1c,
                    double hk, double hs, double tol);

/// What keeps a solution from being a grasp of `grasp_case`, as residuals in units of the
/// ranges' widths (zero when met), each with its gradient in (kappa1, s1).
struct CaseMiss {
  int count = 0;
  double value[4] = {0.0, 0.0, 0.0, 0.0};
  Eigen::Vector2d grad[4];
  double total() const {
    double t = 0.0;
    for (int i = 0; i < count; ++i) t += std::abs(value[i]);
    return t;
  }
};

/// The CaseMiss of solution `e` at kappa1 = k1 (kappa3 = k3), given the gradients dk2 and
/// ds2 of kappa2 and s2 there.
CaseMiss caseMiss(const Arm& arm, double k1, double k3, const TangentCaseSolution& e,
                  int grasp_case, const Eigen::Vector2d& dk2, const Eigen::Vector2d& ds2);

/// Damped Gauss-Newton on caseMiss from (k1, s1): true, with the point, when it reaches a
/// grasp of `grasp_case`. Spends up to *budget evaluations.
bool polishTowardsCase(const Arm& arm, const ObjectCircle& cir, double sigma, int grasp_case,
                       double k1, double s1, double step_k, double step_s, double tol, int* budget,
                       double* out_k1, double* out_s1);

/// A (kappa1, s1) on wrap direction `direction` (sigma = wrapSign(direction)) known to be a
/// grasp of the case: a cell centre, a polished point or a random point of a cell.
struct FeasiblePoint {
  int direction;
  double k1, s1;
};

/// The family of case `grasp_case` over (kappa1, s1, s3): s3 in s3[direction], sampled from
/// `cells`, represented by one of `points` (non-empty).
GraspFamilyPtr makeTangentFamily(int grasp_case, std::shared_ptr<const Arm> arm,
                                 const ObjectCircle& cir, const GraspOptions& options,
                                 const Range s3[2], std::vector<ParameterCell> cells,
                                 std::vector<FeasiblePoint> points);

}  // namespace cgrasp::detail
