// Cases 5-6 for one object circle: section 1 from the base to the circle, then the checks
// that sections 2 and 3 on it can complete the wrap, with the reason when they cannot.
#include <algorithm>

#include "GraspCaseSupport.h"

namespace cgrasp::detail {

void solveOnCircleCases(const std::shared_ptr<const Arm>& arm, const ObjectCircle& cir,
                        const GraspOptions& o, GraspSet* set) {
  CaseReport reports[2];
  reports[0].grasp_case = 5;
  reports[1].grasp_case = 6;
  const double r = cir.radius;
  bool base_inside = false;
  for (double sigma : {1.0, -1.0}) {
    const BaseArc b = baseArc(*arm, cir, sigma, 5, 6, o.tolerance);
    if (b.grasp_case == 0) {
      base_inside = true;
      continue;
    }
    CaseReport& report = reports[b.grasp_case - 5];
    if (!b.problem.empty()) {
      addReason(&report, sigma, b.problem);
      continue;
    }
    const double k = -sigma / r;
    std::string problem;
    Range s2 = admissibleLengths(arm->section(1), k), s3 = admissibleLengths(arm->section(2), k);
    for (int i = 1; i < 3 && problem.empty(); ++i) {
      const SectionSpec& sec = arm->section(i);
      if (!sec.kappa.contains(k, o.tolerance)) {
        problem = "curvature out of range: kappa" + std::to_string(i + 1) + " = " + num(k) +
                  " 1/m on the object circle, section " + std::to_string(i + 1) + " allows " +
                  interval(sec.kappa);
      } else if ((i == 1 ? s2 : s3).min > (i == 1 ? s2 : s3).max) {
        problem = "coupled limits of section " + std::to_string(i + 1) + " admit no length";
      }
    }
    const double lo = o.wrap * kPi * r, hi = 2.0 * kPi * r;
    if (problem.empty() && s2.max + s3.max < lo - o.tolerance) {
      problem = "wrap too short: sections 2 and 3 reach at most " + num(s2.max + s3.max) +
                " m < a*pi*r = " + num(lo) + " m";
    } else if (problem.empty() && s2.min + s3.min > hi + o.tolerance) {
      problem = "wrap too long: sections 2 and 3 are at least " + num(s2.min + s3.min) +
                " m > 2*pi*r = " + num(hi) + " m";
    }
    if (!problem.empty()) {
      addReason(&report, sigma, problem);
      continue;
    }
    // Only the part of the box that can complete the wrap.
    const Range s2f{std::max(s2.min, lo - s3.max), std::min(s2.max, hi - s3.min)};
    const Range s3f{std::max(s3.min, lo - s2.max), std::min(s3.max, hi - s2.min)};
    report.families.push_back(makeOnCircleFamily(b.grasp_case, arm, b, r, o, s2f, s3f));
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) {
      report.reason.clear();
    } else if (report.reason.empty()) {
      report.reason = base_inside
                          ? "out of reach: the arm's base lies inside the object circle"
                          : (report.grasp_case == 5
                                 ? "no section-1 circle externally tangent to the object circle"
                                 : "no section-1 circle containing the object circle "
                                   "(it crosses the base's +z axis)");
    }
    set->cases.push_back(std::move(report));
  }
}

}  // namespace cgrasp::detail
