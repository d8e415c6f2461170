/// \file ExactPlanarChecker.h
/// Collision checking of a planar arm on the exact tubes: each section's backbone is a
/// circular arc and every distance (arc to circle, arc to polygon edge, arc to arc) is
/// computed in closed form (PlanarGeometry.h). Hand-written planar boxes skip far pairs.
/// It is the reference the FCL checker is tested against, and the fast path for planar
/// scenes (no capsule approximation, no GJK).
#pragma once

#include <vector>

#include "cgrasp/validity/CollisionChecker.h"
#include "cgrasp/validity/PlanarGeometry.h"

namespace cgrasp {

/// Exact checker for planar arms (all phi = 0). Thread-safe; allocation-free per query.
class ExactPlanarChecker : public CollisionChecker {
 public:
  /// Throws InputError when the scene is invalid or the arm is spatial.
  explicit ExactPlanarChecker(Scene scene);
  ~ExactPlanarChecker() override;

  bool collides(const Configuration& q) const override;
  Margins margins(const Configuration& q) const override;
  /// Exact below the caps; an object whose box (or a section pair whose boxes) is already
  /// further than its cap is not looked at, and a polygon's edges stop at the cap.
  Margins cappedMargins(const Configuration& q, const Margins& cap) const override;
  void evaluate(const Configuration& q, Evaluation* out) const override;
  std::string name() const override { return "exact"; }

  /// Exact distance from a section arc to object k's solid outline (0 when they overlap).
  double objectDistance(const Arc& arc, int k) const;
  /// The backbone arcs of q, base first, with a box around each (tight: endpoints and the
  /// circle's axis-extreme points on the arc); both arrays hold q.sections() entries.
  static void sectionArcs(const Configuration& q, Arc* arcs, Box2* boxes);

 private:
  /// An object's outline prepared for the exact tests (defined in the implementation).
  struct Object;
  std::vector<Object> objects_;
  std::vector<int> order_;  ///< object indices, circles first (cheapest tests)
  int target_ = -1;         ///< index of the target object, or -1
};

}  // namespace cgrasp
