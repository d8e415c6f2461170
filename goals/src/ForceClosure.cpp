#include "cgrasp/goals/ForceClosure.h"

#include <libqhull_r/libqhull_r.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Where Qhull writes its messages: nowhere. Degenerate wrench sets are an expected
/// outcome ("not force closure"), not something to report on stderr. One stream for the
/// process; stdio streams lock themselves, so concurrent calls may share it.
FILE* quietSink() {
  static FILE* const sink = [] {
    FILE* f = std::fopen("/dev/null", "w");
    return f ? f : std::tmpfile();
  }();
  return sink;
}

/// True when the wrenches span 3-D affinely (not all on one plane, line or point): the
/// smallest eigenvalue of their scatter is not negligible against the largest.
bool spansSpace(const std::vector<Eigen::Vector3d>& w) {
  if (w.size() < 4) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : w) mean += x;
  mean /= static_cast<double>(w.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& x : w) scatter += (x - mean) * (x - mean).transpose();
  const Eigen::Vector3d ev =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter, Eigen::EigenvaluesOnly).eigenvalues();
  return ev(2) > 0.0 && ev(0) > 1e-12 * ev(2);
}

}  // namespace

std::vector<Eigen::Vector3d> contactWrenches(const std::vector<GraspContact>& contacts, double mu,
                                             const ObjectFrame& frame) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(contacts.size() * 2);
  const double rho = frame.radius > 0.0 ? frame.radius : 1.0;
  auto add = [&](const Eigen::Vector2d& arm, const Eigen::Vector2d& f) {
    out.emplace_back(f.x(), f.y(), (arm.x() * f.y() - arm.y() * f.x()) / rho);
  };
  for (const auto& c : contacts) {
    const Eigen::Vector2d arm = c.point - frame.reference;
    const Eigen::Vector2d t(-c.normal.y(), c.normal.x());
    if (mu > 0.0) {
      add(arm, c.normal + mu * t);
      add(arm, c.normal - mu * t);
    } else {
      add(arm, c.normal);  // both edges coincide
    }
  }
  return out;
}

double ferrariCannyEpsilon(const std::vector<Eigen::Vector3d>& wrenches, double epsilon_floor) {
  // Qhull would stop on a flat initial simplex (and say so): decide that case here.
  if (!spansSpace(wrenches)) return 0.0;
  std::vector<coordT> points;
  points.reserve(wrenches.size() * 3);
  for (const auto& w : wrenches) points.insert(points.end(), {w.x(), w.y(), w.z()});
  // A Qhull state of its own per call: the reentrant library keeps nothing global.
  auto qh = std::make_unique<qhT>();
  FILE* err = quietSink();
  qh_zero(qh.get(), err);
  // 'QJ' joggles the input instead of merging coplanar facets: wrenches of contacts on a
  // circle about o all lie on two planes (torque +-mu R / rho), where merging is several
  // times slower. The joggle (~1e-11 relative) is far below any epsilon that matters.
  char command[] = "qhull QJ";
  const int code = qh_new_qhull(qh.get(), 3, static_cast<int>(wrenches.size()), points.data(),
                                False, command, nullptr, err);
  double epsilon = std::numeric_limits<double>::infinity();
  if (code == 0) {
    // Facet hyperplanes are normal . x + offset = 0 with outward unit normals, so the
    // origin lies at signed distance `offset` from each: inside iff every offset < 0.
    for (const facetT* f = qh->facet_list; f && f->next; f = f->next)
      epsilon = std::min(epsilon, -f->offset);
  } else {
    epsilon = 0.0;
  }
  qh_freeqhull(qh.get(), !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh.get(), &still_long, &total_long);
  return std::isfinite(epsilon) && epsilon > epsilon_floor ? epsilon : 0.0;
}

double largestNormalGap(const std::vector<GraspContact>& contacts) {
  if (contacts.empty()) return 2.0 * kPi;
  std::vector<double> angles;
  angles.reserve(contacts.size());
  for (const auto& c : contacts) angles.push_back(std::atan2(c.normal.y(), c.normal.x()));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2.0 * kPi - angles.back();
  for (size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap;
}

GraspQuality evaluateContacts(std::vector<GraspContact> contacts, double mu,
                              const ObjectFrame& frame, const ForceClosureOptions& options) {
  GraspQuality g;
  const double gap = largestNormalGap(contacts);
  g.enclosure = !contacts.empty() && gap < kPi - options.enclosure_margin;
  if (!options.epsilon_only_if_needed || (mu > 0.0 && g.enclosure))
    g.epsilon = ferrariCannyEpsilon(contactWrenches(contacts, mu, frame), options.epsilon_floor);
  g.contact_arc = contacts.empty() ? 0.0 : 2.0 * kPi - gap;
  g.max_depth = -std::numeric_limits<double>::infinity();
  for (const auto& c : contacts) g.max_depth = std::max(g.max_depth, c.depth);
  if (contacts.empty()) g.max_depth = 0.0;
  // The decision (docs/GRASPING.md): planar closure, friction to carry the weight, and
  // normals that enclose the object so the squeeze cannot push it out.
  g.force_closure = g.epsilon > 0.0 && mu > 0.0 && g.enclosure;
  g.quality = g.force_closure ? g.epsilon : 0.0;
  g.contacts = std::move(contacts);
  return g;
}

GraspQuality evaluateGrasp(const Arm& arm, const Configuration& q, const SceneObject& target,
                           double squeeze, const ForceClosureOptions& options) {
  const ObjectFrame frame = objectFrame(target);
  GraspQuality g = evaluateContacts(graspContacts(arm, q, target, frame, options.contacts),
                                    target.friction, frame, options);
  g.within_squeeze = g.max_depth <= squeeze + options.contacts.contact_tolerance;
  return g;
}

}  // namespace cgrasp
