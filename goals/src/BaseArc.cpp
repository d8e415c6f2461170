// Cases 5-10 start alike: section 1 from the base ends tangent to the circle that
// section 2 lies on, one solution per wrap direction, in closed form.
#include "GraspCaseSupport.h"

namespace cgrasp::detail {

BaseArc baseArc(const Arm& arm, const ObjectCircle& cir, double sigma, int external_case,
                int internal_case, double tol) {
  BaseArc b;
  b.sigma = sigma;
  Eigen::Vector2d w;
  const Eigen::Vector2d t0(0.0, 1.0), n0(-1.0, 0.0);  // at the base, heading 0
  if (!tangentCurvature(Eigen::Vector2d::Zero(), n0, cir.center, cir.radius, sigma, &b.k1, &w)) {
    b.problem = "out of reach: the arm's base lies inside the object circle";
    return b;
  }
  const double k2 = -sigma / cir.radius;
  // The base outside the circle makes an internal tangency one where C1 contains it.
  b.grasp_case = b.k1 * k2 <= 0.0 ? external_case : internal_case;
  const SectionSpec& sec1 = arm.section(0);
  if (!completeArc(PlanarPose{}, t0, n0, w, b.k1, cir.center, cir.radius, sigma, &b.s1, &b.p1)) {
    b.problem = "out of reach: section 1 cannot end tangent to the object circle";
  } else if (!sec1.kappa.contains(b.k1, tol)) {
    b.problem = "curvature out of range: kappa1 = " + num(b.k1) + " 1/m, section 1 allows " +
                interval(sec1.kappa);
  } else if (!sec1.length.contains(b.s1, tol)) {
    b.problem = (b.s1 > sec1.length.max ? "out of reach: s1 = " : "too close: s1 = ") + num(b.s1) +
                " m, section 1 allows " + interval(sec1.length);
  } else if (!sec1.admits(b.k1, b.s1, tol)) {
    b.problem = "coupled kappa-length limits of section 1 exclude kappa1 = " + num(b.k1) +
                ", s1 = " + num(b.s1);
  }
  return b;
}

}  // namespace cgrasp::detail
