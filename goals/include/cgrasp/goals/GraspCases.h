/// \file GraspCases.h
/// Grasping configurations of a planar three-section arm for all ten cases of the
/// paper's Table I (Secs. III-V), with CONVENTIONS.md §4 as the normative definition.
///
/// Every case is solved in closed form from one fact: a section that starts at pose
/// (p, psi) with normal n and ends tangent to a circle (c, r) has the curvature
///   kappa = 2 (w.n + sigma r) / (|w|^2 - r^2),   w = c - p,
/// where the next section continues on the circle with curvature kappa_next = -sigma / r:
/// sigma = +1 wraps clockwise, -1 counter-clockwise. The formula is linear in kappa (no
/// radius, no centre at infinity), so a straight section is just kappa = 0; its end normal is
/// normalize(n - kappa w) and its length follows from the heading change (chord over
/// sinc for small turns). It needs p outside the circle (|w| > r), which also makes
/// every internal C2-C3 tangency one where C2 contains cir, as the table requires.
///
/// - Cases 1-4 (one circle): parametrised by (kappa1, s1) over section 1's box, sheet =
///   sigma; kappa2 and s2 then follow in closed form, and s3 is free in
///   [max(a pi r, s3 min), min(2 pi r, s3 max)] (cut by coupled limits). Which of cases
///   1-4 a point belongs to follows from the curvature signs: C1-C2 external iff
///   kappa1 kappa2 <= 0, C2-C3 external iff kappa2 kappa3 <= 0 (a straight section, the
///   limit of both, counts as external); internal C1-C2 also needs C1 to contain C2
///   (|kappa1| <= |kappa2|), otherwise the point is in no case. The paper's "two
///   solutions per (kappa1, kappa2)" are two values of s1 here. Set-up is a branch and
///   bound over cells of (kappa1, s1): each cell is evaluated exactly at its centre and
///   given sound bounds of kappa2 and s2 over the whole cell (from how far section 1's
///   tip and normal can move in it), which exclude the cases whose curvature signs,
///   kappa2 range or s2 range it cannot meet. Cells are split, breadth first, while a case
///   they may hold has no feasible point yet, and down to `cover_depth` for every case.
///   A case is infeasible when the bounds exclude it from every cell: a proof, not a
///   sampling. Only a feasible set that the bounds cannot exclude from cells of the finest
///   level (`refine_depth`, or where `refine_budget` runs out) and that holds no centre
///   and no random point of them is reported "unresolved". Sampling is uniform over the
///   feasible set within the case's cells (by rejection); their union contains it all.
/// - Cases 5-6: kappa1 from the formula at the base (one per wrap direction), s2 and s3
///   free with s2 + s3 in [a pi r, 2 pi r]: each circle solution is a 2-D family over
///   (s2, s3); its representative takes the middle of the feasible s2, then of s3.
/// - Cases 7-10: kappa1 from the formula at the base for the circle section 2 lies on;
///   section 2 runs along it to v1, section 3 continues on the other circle turning the
///   same way; each circle solution is a 1-D family over s3 (representative: middle).
#pragma once

#include <string>
#include <vector>

#include "cgrasp/goals/GraspFamily.h"
#include "cgrasp/goals/ObjectCircle.h"
#include "cgrasp/goals/TangentPairs.h"
#include "cgrasp/kinematics/Arm.h"

namespace cgrasp {

struct GraspOptions {
  double wrap = 1.0;         ///< a in (0, 2]: arm on the object circle >= a pi r
  int family_grid = 2;       ///< cases 1-4: set-up starts from about G x G cells of (kappa1, s1)
  double tolerance = 1e-12;  ///< slack of the range checks (Arm::admits)
  /// Cases 1-4: the deepest level of cell splitting (cells of 1/(G 2^depth) of section
  /// 1's ranges), the cap on cell evaluations, and the level down to which every case's
  /// cells are split whether or not it has a point (tighter cells, cheaper sampling).
  int refine_depth = 8;
  int refine_budget = 4000;
  int cover_depth = 2;
  /// Cases 1-4: the lever (m) at which a change of section 1's heading is weighed against
  /// a move of its tip when the start cells are shaped (about the reach of sections 2-3
  /// to the object; it changes only how the search starts, never what it finds).
  double cell_shape_lever = 0.4;
};

/// The outcome of one case for one set of object circles.
struct CaseReport {
  int grasp_case = 0;
  bool feasible = false;
  std::string reason;                    ///< why not, when infeasible
  std::vector<GraspFamilyPtr> families;  ///< non-empty families (one per circle solution)
};

/// All cases the circle count allows, in case order.
struct GraspSet {
  std::vector<ObjectCircle> circles;  ///< cir, or cir1 and cir2
  double wrap = 1.0;
  std::vector<CaseReport> cases;
  bool anyFeasible() const;
  const CaseReport& report(int grasp_case) const;  ///< throws std::out_of_range
};

/// Cases 1-6 for one object circle. Throws InputError for a non-finite or non-positive
/// radius or a wrap outside (0, 2].
GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir, const GraspOptions& options = {});

/// Cases 7-10 for two internally tangent circles, cir1 the larger. Throws InputError
/// when they are not internally tangent (relative tolerance 1e-9 of r1). `pair` is
/// stored in every configuration.
GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir1, const ObjectCircle& cir2,
                     const GraspOptions& options = {}, int pair = -1);

/// Everything for an object polygon: cases 1-6 on its minimum enclosing circle, and
/// 7-10 on every tangent pair (one report per case, families of all pairs together;
/// `circles` holds the enclosing circle then each pair's cir2). InputError if degenerate.
GraspSet solveGrasps(const Arm& arm, const std::vector<Eigen::Vector2d>& polygon,
                     const GraspOptions& options = {},
                     std::vector<TangentPair>* pairs_out = nullptr);

/// The tangent point of two internally tangent circles; InputError if they are not.
Eigen::Vector2d internalTangentPoint(const ObjectCircle& cir1, const ObjectCircle& cir2);

}  // namespace cgrasp
