// Grasping configurations for the ten cases of the paper's Table I (Secs. III-V), solved
// with one closed form (see GraspCases.h) and checked exactly against the arm: the public
// entry points, which check their input and gather the cases of each file.
#include "cgrasp/goals/GraspCases.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "GraspCaseSupport.h"
#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"

namespace cgrasp {

using detail::interval;
using detail::num;

namespace {

void requireCircle(const ObjectCircle& c, const char* what) {
  if (!c.center.allFinite() || !std::isfinite(c.radius) || !(c.radius > 0.0)) {
    throw InputError(std::string(what) + ": center (" + num(c.center.x()) + ", " +
                     num(c.center.y()) + ") radius " + num(c.radius) +
                     ": expected finite numbers and a positive radius");
  }
}

void requireOptions(const Arm& arm, const GraspOptions& o) {
  if (!(o.wrap > 0.0 && o.wrap <= 2.0)) {
    throw InputError("wrap: " + num(o.wrap) + " is outside (0, 2]");
  }
  if (!(o.cell_shape_lever > 0.0) || !std::isfinite(o.cell_shape_lever)) {
    throw InputError("cell_shape_lever: expected a positive length in metres, got " +
                     num(o.cell_shape_lever));
  }
  if (arm.sectionCount() != 3) {
    throw InputError("arm '" + arm.name() + "': grasping configurations need 3 sections, got " +
                     std::to_string(arm.sectionCount()));
  }
  if (arm.isSpatial()) {
    throw InputError("arm '" + arm.name() + "': planar grasping needs a planar arm");
  }
}

}  // namespace

bool GraspSet::anyFeasible() const {
  return std::any_of(cases.begin(), cases.end(), [](const CaseReport& c) { return c.feasible; });
}

const CaseReport& GraspSet::report(int grasp_case) const {
  for (const auto& c : cases) {
    if (c.grasp_case == grasp_case) return c;
  }
  throw std::out_of_range("grasp case " + std::to_string(grasp_case) + " not in this set");
}

GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir, const GraspOptions& options) {
  requireOptions(arm, options);
  requireCircle(cir, "circle");
  auto shared = std::make_shared<const Arm>(arm);
  GraspSet set;
  set.circles = {cir};
  set.wrap = options.wrap;
  set.cases.reserve(6);
  detail::solveTangentCases(shared, cir, options, &set);
  detail::solveOnCircleCases(shared, cir, options, &set);
  return set;
}

Eigen::Vector2d internalTangentPoint(const ObjectCircle& cir1, const ObjectCircle& cir2) {
  requireCircle(cir1, "cir1");
  requireCircle(cir2, "cir2");
  const Eigen::Vector2d d = cir2.center - cir1.center;
  const double gap = d.norm() - (cir1.radius - cir2.radius);
  if (!(cir2.radius < cir1.radius) || !(std::abs(gap) <= 1e-9 * cir1.radius) || !(d.norm() > 0.0)) {
    throw InputError("circles: cir2 (center (" + num(cir2.center.x()) + ", " +
                     num(cir2.center.y()) + "), radius " + num(cir2.radius) +
                     ") is not internally tangent to cir1 (center (" + num(cir1.center.x()) + ", " +
                     num(cir1.center.y()) + "), radius " + num(cir1.radius) +
                     "): need |c1 - c2| = r1 - r2 > 0");
  }
  return cir1.center + cir1.radius * d / d.norm();
}

GraspSet solveGrasps(const Arm& arm, const ObjectCircle& cir1, const ObjectCircle& cir2,
                     const GraspOptions& o, int pair) {
  requireOptions(arm, o);
  const Eigen::Vector2d v1 = internalTangentPoint(cir1, cir2);
  auto shared = std::make_shared<const Arm>(arm);
  GraspSet set;
  set.circles = {cir1, cir2};
  set.wrap = o.wrap;
  CaseReport reports[4];
  for (int i = 0; i < 4; ++i) reports[i].grasp_case = 7 + i;
  bool base_inside = false;
  // Section 2 on A, section 3 on B: (A, B) = (cir1, cir2) for cases 7/9, swapped for 8/10.
  for (int swap = 0; swap < 2; ++swap) {
    const ObjectCircle& a = swap == 0 ? cir1 : cir2;
    const ObjectCircle& bcir = swap == 0 ? cir2 : cir1;
    for (double sigma : {1.0, -1.0}) {
      const detail::BaseArc b = detail::baseArc(arm, a, sigma, 7 + swap, 9 + swap, o.tolerance);
      if (b.grasp_case == 0) {
        base_inside = true;
        continue;
      }
      CaseReport& report = reports[b.grasp_case - 7];
      if (!b.problem.empty()) {
        detail::addReason(&report, sigma, b.problem);
        continue;
      }
      // Section 2 along A from p1 to v1; internally tangent circles keep the turn's sign.
      const double k2 = -sigma / a.radius, k3 = -sigma / bcir.radius;
      const Eigen::Vector2d n1 = normalAt(b.p1.heading);
      const Eigen::Vector2d nv = k2 * (a.center - v1);
      const double theta = std::atan2(cross(n1, nv), n1.dot(nv));
      const double s2 = detail::headingChange(theta, k2) / k2;
      const SectionSpec& sec2 = arm.section(1);
      std::string problem;
      if (!sec2.kappa.contains(k2, o.tolerance)) {
        problem = "curvature out of range: kappa2 = " + num(k2) + " 1/m on " +
                  (swap == 0 ? "cir1" : "cir2") + ", section 2 allows " + interval(sec2.kappa);
      } else if (!sec2.admits(k2, s2, o.tolerance)) {
        const Range s = admissibleLengths(sec2, k2);
        problem = "length out of range: section 2 needs s2 = " + num(s2) + " m to reach v1, " +
                  "it allows " + interval(s);
      } else {
        problem = detail::wrapProblem(arm.section(2), 3, k3, bcir.radius, o.wrap);
      }
      if (!problem.empty()) {
        detail::addReason(&report, sigma, problem);
        continue;
      }
      const Range s3 = detail::wrapLengths(arm.section(2), k3, bcir.radius, o.wrap);
      report.families.push_back(
          detail::makePairFamily(b.grasp_case, shared, b, k2, s2, k3, s3, o, pair));
    }
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) {
      report.reason.clear();
    } else if (report.reason.empty()) {
      report.reason = base_inside ? "out of reach: the arm's base lies inside an object circle"
                                  : "no section-1 circle with this case's tangency";
    }
    set.cases.push_back(std::move(report));
  }
  return set;
}

GraspSet solveGrasps(const Arm& arm, const std::vector<Eigen::Vector2d>& polygon,
                     const GraspOptions& o, std::vector<TangentPair>* pairs_out) {
  const ObjectCircle mec = minimumEnclosingCircle(polygon);
  GraspSet set = solveGrasps(arm, mec, o);
  const std::vector<TangentPair> pairs = tangentPairs(polygon, mec);
  CaseReport reports[4];
  for (int i = 0; i < 4; ++i) {
    reports[i].grasp_case = 7 + i;
    if (pairs.empty()) {
      reports[i].reason =
          "no internally tangent pair: no vertex inside the enclosing circle bounds a side";
    }
  }
  for (size_t p = 0; p < pairs.size(); ++p) {
    set.circles.push_back(pairs[p].cir2);
    const GraspSet sub = solveGrasps(arm, pairs[p].cir1, pairs[p].cir2, o, static_cast<int>(p));
    for (int i = 0; i < 4; ++i) {
      const CaseReport& r = sub.cases[static_cast<size_t>(i)];
      for (const auto& f : r.families) reports[i].families.push_back(f);
      if (!r.feasible && reports[i].reason.empty()) {
        reports[i].reason = "pair " + std::to_string(p) + ": " + r.reason;
      }
    }
  }
  for (CaseReport& report : reports) {
    report.feasible = !report.families.empty();
    if (report.feasible) report.reason.clear();
    set.cases.push_back(std::move(report));
  }
  if (pairs_out) *pairs_out = pairs;
  return set;
}

}  // namespace cgrasp
