// The pieces every grasp case uses: report text, the closed form of a section that ends
// tangent to a circle (GraspCases.h), the wrap checks and a configuration's geometry.
#include "GraspCaseSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cgrasp/kinematics/PlanarPrimitives.h"
#include "cgrasp/kinematics/Sinc.h"

namespace cgrasp::detail {

std::string num(double v) {
  // printf's %.4g is std::to_chars' general format at precision 4, and its code is what
  // a process has already run (argument parsing formats numbers): libstdc++'s to_chars
  // would be three more pages of code, faulted in by every analysis that reports a case
  // it cannot reach.
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.4g", v);
  return std::string(buf, static_cast<size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

std::string interval(double lo, double hi) {
  return "[" + num(lo) + ", " + num(hi) + "]";
}

std::string interval(const Range& r) {
  return interval(r.min, r.max);
}

const char* directionName(double sigma) {
  return sigma > 0.0 ? "clockwise" : "counter-clockwise";
}

void addReason(CaseReport* report, double sigma, const std::string& problem) {
  if (!report->reason.empty()) report->reason += "; ";
  report->reason += std::string(directionName(sigma)) + " wrap: " + problem;
}

double headingChange(double theta, double kappa) {
  if (kappa > 0.0 && theta < 0.0) return theta + 2.0 * kPi;
  if (kappa < 0.0 && theta > 0.0) return theta - 2.0 * kPi;
  return theta;
}

bool tangentCurvature(const Eigen::Vector2d& from, const Eigen::Vector2d& n,
                      const Eigen::Vector2d& c, double r, double sigma, double* kappa,
                      Eigen::Vector2d* w) {
  *w = c - from;
  const double power = w->squaredNorm() - r * r;
  if (!(power > 1e-12 * r * r)) return false;
  *kappa = 2.0 * (w->dot(n) + sigma * r) / power;
  return true;
}

// No trigonometry but one atan2. The end normal is normalize(n - kappa w), finite for
// every kappa including 0. The turn delta follows from
// (cos delta, sin delta) = (1 - kappa n.w, -kappa n x w) / |n - kappa w|; a small turn's
// length is the chord over sinc(delta / 2), with sin(delta / 2) from the half-angle
// formula (|delta| <= pi/2 there), which stays exact as kappa -> 0.
bool completeArc(const PlanarPose& from, const Eigen::Vector2d& t, const Eigen::Vector2d& n,
                 const Eigen::Vector2d& w, double kappa, const Eigen::Vector2d& c, double r,
                 double sigma, double* length, PlanarPose* end) {
  const Eigen::Vector2d m = n - kappa * w;
  const double norm = m.norm();
  if (!(norm > 1e-15)) return false;  // concentric: no tangency
  const double x = 1.0 - kappa * n.dot(w), y = -kappa * cross(n, w);
  const double theta = std::atan2(y, x);
  const double delta = headingChange(theta, kappa);
  end->point = c + (sigma * r / norm) * m;
  end->heading = from.heading + delta;
  if (std::abs(delta) > 0.5 * kPi) {
    *length = delta / kappa;  // a large turn implies kappa far from 0
  } else {
    const double half = 0.5 * delta;
    const double cos_half = std::sqrt(0.5 * (1.0 + x / norm));
    const double sin_half = y / (2.0 * norm * cos_half);
    const Eigen::Vector2d chord = end->point - from.point;
    // The chord runs along t(psi + delta/2) = cos(half) t + sin(half) n.
    *length = chord.dot(cos_half * t + sin_half * n) / sincFrom(half, sin_half);
  }
  return true;
}

Range wrapLengths(const SectionSpec& spec, double kappa, double r, double wrap) {
  Range s = admissibleLengths(spec, kappa);
  s.min = std::max(s.min, wrap * kPi * r);
  s.max = std::min(s.max, 2.0 * kPi * r);
  return s;
}

WrapFault wrapFault(const SectionSpec& spec, double kappa, double r, double wrap) {
  if (!spec.kappa.contains(kappa, 1e-12)) return WrapFault::kCurvature;
  const Range s = admissibleLengths(spec, kappa);
  if (s.min > s.max) return WrapFault::kCoupledLimits;
  if (s.max < wrap * kPi * r - 1e-12) return WrapFault::kTooShort;
  if (s.min > 2.0 * kPi * r + 1e-12) return WrapFault::kTooLong;
  return WrapFault::kNone;
}

std::string wrapProblem(const SectionSpec& spec, int section, double kappa, double r, double wrap) {
  const std::string name = "section " + std::to_string(section);
  const Range s = admissibleLengths(spec, kappa);
  switch (wrapFault(spec, kappa, r, wrap)) {
    case WrapFault::kCurvature:
      return "curvature out of range: kappa" + std::to_string(section) + " = " + num(kappa) +
             " 1/m on the object circle, " + name + " allows " + interval(spec.kappa);
    case WrapFault::kCoupledLimits:
      return "coupled limits of " + name + " admit no length at this curvature";
    case WrapFault::kTooShort:
      return "wrap too short: " + name + " reaches at most " + num(s.max) +
             " m < a*pi*r = " + num(wrap * kPi * r) + " m";
    case WrapFault::kTooLong:
      return "wrap too long: " + name + " is at least " + num(s.min) +
             " m > 2*pi*r = " + num(2.0 * kPi * r) + " m";
    case WrapFault::kNone:
      break;
  }
  return "";
}

void fillGeometry(GraspConfiguration* g, int tangent_count) {
  PlanarPose tips[4];
  planarTips(g->q, tips);
  for (int i = 0; i < 4; ++i) g->points[static_cast<size_t>(i)] = tips[i].point;
  g->tangent_points[0] = tips[1].point;
  g->tangent_points[1] = tips[2].point;
  g->tangent_count = tangent_count;
  g->wrap_direction = g->q.kappa[2] > 0.0 ? 1 : -1;
}

GraspConfiguration feasibleAt(const GraspFamily& family, int direction, const double* params,
                              const char* message) {
  GraspConfiguration g;
  if (!family.evaluate(direction, params, &g)) throw std::logic_error(message);
  return g;
}

}  // namespace cgrasp::detail
