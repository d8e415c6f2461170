// What the grasp-case files share (private to goals/src, not installed): constants, the
// report formatting, the tangent-section closed form of GraspCases.h, the wrap checks,
// section 1 from the base and the families of cases 5-10 (cases 1-4: TangentCases.h).
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cgrasp/goals/GraspCases.h"
#include "cgrasp/kinematics/PlanarKinematics.h"

namespace cgrasp::detail {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The wrap sign sigma of a wrap direction index: +1 (clockwise) for 0, -1 for 1.
inline double wrapSign(int direction) {
  return direction == 0 ? 1.0 : -1.0;
}

// ---- Report text.

/// v as printf's %.4g would write it (std::to_chars is specified so), without printf's cost.
std::string num(double v);
/// "[lo, hi]" in num's format.
std::string interval(double lo, double hi);
std::string interval(const Range& r);
/// "clockwise" for sigma > 0, else "counter-clockwise".
const char* directionName(double sigma);
/// Appends "<direction> wrap: <problem>" to the report's reason, "; "-separated.
void addReason(CaseReport* report, double sigma, const std::string& problem);

// ---- The tangent-section closed form (GraspCases.h).

/// Heading change of an arc of curvature kappa whose normal turns by the angle theta in
/// (-pi, pi]: the representative of theta (mod 2 pi) on kappa's side of zero.
double headingChange(double theta, double kappa);

/// Curvature of the section that leaves `from` and ends tangent to (c, r), the next
/// section continuing on that circle with curvature -sigma / r; *w = c - from. False when
/// `from` is on or inside the circle (no such section ends on it from outside).
bool tangentCurvature(const Eigen::Vector2d& from, const Eigen::Vector2d& n,
                      const Eigen::Vector2d& c, double r, double sigma, double* kappa,
                      Eigen::Vector2d* w);

/// The end of that section: its length and end pose, from the start's unit tangent t and
/// normal n. False when its circle is concentric with (c, r) (no tangency).
bool completeArc(const PlanarPose& from, const Eigen::Vector2d& t, const Eigen::Vector2d& n,
                 const Eigen::Vector2d& w, double kappa, const Eigen::Vector2d& c, double r,
                 double sigma, double* length, PlanarPose* end);

// ---- The wrap on an object circle.

/// The wrap-compatible interval of a section of curvature kappa on a circle of radius r.
Range wrapLengths(const SectionSpec& spec, double kappa, double r, double wrap);

/// Why a section of curvature kappa on a circle of radius r cannot provide the wrap.
enum class WrapFault { kNone, kCurvature, kCoupledLimits, kTooShort, kTooLong };
WrapFault wrapFault(const SectionSpec& spec, double kappa, double r, double wrap);

/// wrapFault as text, or "" when the section can provide the wrap (the numbers cost
/// formatting: ask wrapFault where only the verdict is needed).
std::string wrapProblem(const SectionSpec& spec, int section, double kappa, double r, double wrap);

// ---- Grasping configurations.

/// Tips, tangent points and wrap direction of g from g->q.
void fillGeometry(GraspConfiguration* g, int tangent_count);

/// family.evaluate(direction, params), which set-up found feasible: throws
/// std::logic_error(message) if it is not.
GraspConfiguration feasibleAt(const GraspFamily& family, int direction, const double* params,
                              const char* message);

// ---- Cases 5-10: section 1 ends tangent to the circle section 2 lies on.

struct BaseArc {
  double sigma = 1.0, k1 = 0.0, s1 = 0.0;
  PlanarPose p1;
  std::string problem;  // "" when section 1 is admissible
  int grasp_case = 0;   // 0 when the base lies inside the circle
};

/// Section 1 from the base to circle `cir`, section 2 on it with curvature -sigma / r:
/// grasp_case is external_case or internal_case by the C1-C2 tangency.
BaseArc baseArc(const Arm& arm, const ObjectCircle& cir, double sigma, int external_case,
                int internal_case, double tol);

/// Cases 5-6: sections 2 and 3 on the circle of radius r; free (s2, s3) in the box s2 x s3
/// with s2 + s3 in [a pi r, 2 pi r].
GraspFamilyPtr makeOnCircleFamily(int grasp_case, std::shared_ptr<const Arm> arm,
                                  const BaseArc& base, double r, const GraspOptions& options,
                                  const Range& s2, const Range& s3);

/// Cases 7-10: section 2 (k2, s2) on circle A to v1, section 3 of curvature k3 on circle B;
/// free s3.
GraspFamilyPtr makePairFamily(int grasp_case, std::shared_ptr<const Arm> arm, const BaseArc& base,
                              double k2, double s2, double k3, const Range& s3,
                              const GraspOptions& options, int pair);

// ---- The cases of one object circle (each appends its reports to set->cases).

/// Cases 1-4 (TangentCases.cpp).
void solveTangentCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                       const GraspOptions& options, GraspSet* set);
/// Cases 5-6 (OnCircleCases.cpp).
void solveOnCircleCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                        const GraspOptions& options, GraspSet* set);

}  // namespace cgrasp::detail
