/// \file FclChecker.h
/// Collision checking with FCL: each section's tube is covered by chord capsules
/// (ArcCapsules.h), obstacles are FCL solids (circle: tall Cylinder, box: Box, polygon:
/// Convex prisms of its convex parts), tested with GST_LIBCCD at gjk tolerance 1e-9.
/// Hand-computed tight planar boxes around every capsule, section and obstacle part skip
/// the narrow phase for far pairs (FCL's own boxes are loose for rotated shapes).
///
/// The capsules contain the tubes, so every contact of a tube is found; a contact may be
/// reported up to the excess e early. That is right for obstacles and self-contact, but a
/// grasp touches its target by design: a capsule contact with the target is therefore
/// re-judged on the exact tube (ExactPlanarChecker::objectDistance), as §6 permits.
///
/// Thread safety: obstacles are built once and only read; capsules are stack objects built
/// per query and each thread has its own FCL result scratch, so queries may run
/// concurrently. No heap allocation per query in this code (FCL itself does not allocate
/// for shape pairs without contact generation).
#pragma once

#include <memory>
#include <vector>

#include "cgrasp/validity/CollisionChecker.h"
#include "cgrasp/validity/ExactPlanarChecker.h"
#include "cgrasp/validity/PlanarGeometry.h"

namespace cgrasp {

/// Options of the capsule cover.
struct FclCheckerOptions {
  double excess = 1e-3;  ///< largest excess of the capsules over the tube, metres
};

class FclChecker : public CollisionChecker {
 public:
  explicit FclChecker(Scene scene, FclCheckerOptions options = {});
  ~FclChecker() override;

  bool collides(const Configuration& q) const override;
  /// Lower bounds: capsule distances (GJK, less 50 um for its overestimate), exact for the
  /// target. A capsule in contact contributes -(required clearance), the worst possible.
  Margins margins(const Configuration& q) const override;
  void evaluate(const Configuration& q, Evaluation* out) const override;
  std::string name() const override { return "fcl"; }
  const FclCheckerOptions& options() const { return options_; }
  /// Number of FCL obstacle solids (convex parts count separately).
  int solidCount() const;

 private:
  struct Solid;
  struct Query;
  void buildQuery(const Configuration& q, Query* query) const;
  bool sectionHitsObject(const Query& query, int section, int object) const;
  bool sectionsTouch(const Query& query, int i, int j) const;

  FclCheckerOptions options_;
  std::vector<std::unique_ptr<Solid>> solids_;
  std::vector<std::vector<int>> object_solids_;  // solid indices of each object
  std::vector<Box2> object_boxes_;
  std::unique_ptr<ExactPlanarChecker> exact_target_;
  int target_ = -1;
};

}  // namespace cgrasp
