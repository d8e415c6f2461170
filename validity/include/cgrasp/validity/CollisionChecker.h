/// \file CollisionChecker.h
/// The rules of a valid configuration (CONVENTIONS.md §6) and the interface both collision
/// checkers implement.
///
/// A configuration is valid when it is inside the arm's limits (kappa and length ranges and
/// coupled polygons, Arm::admits) and its margin is not negative (down to a tolerance of
/// 1e-9 m: tiny numerical overlaps are never collisions). The margin is the smallest of
///  - d(backbone_i, object) - r_i                  for every object other than the target,
///  - d(backbone_i, target) - (r_i - squeeze)      for the target (it may be pressed by squeeze),
///  - d(backbone_i, backbone_j) - (r_i + r_j)      for non-adjacent sections, |i - j| >= 2,
/// where d is the distance from a section's backbone arc to a solid outline (0 inside it).
/// The margin is what `clearance` reports: a signed distance in metres, 0 at exact contact
/// (a grasp touches its target with margin 0), negative when something is violated.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

/// Overlaps smaller than this are numerical noise, never collisions (metres).
constexpr double kContactTolerance = 1e-9;

/// The two kinds of margin, kept apart because they change at different rates along a
/// motion: an object margin shrinks at most as fast as the backbone moves, a self margin
/// up to twice as fast (both sections move).
struct Margins {
  double objects = 0.0;  ///< objects other than the target; metres
  double target = 0.0;   ///< the target, with its squeeze allowance; metres
  double self = 0.0;     ///< non-adjacent section pairs; metres
  double min() const { return std::min({objects, target, self}); }
};

/// The full verdict on one configuration.
struct Evaluation {
  bool valid = false;
  bool limits = false;           ///< true when outside the limits
  bool self = false;             ///< true when two non-adjacent sections touch
  double clearance = 0.0;        ///< the margin (see file comment); metres
  std::vector<int> hit_objects;  ///< indices into Scene::objects that are touched
  /// `hits` of CONVENTIONS.md §7: the touched object ids, then "self" and "limits".
  std::vector<std::string> hitNames(const Scene& scene) const;
};

/// Shared interface of the exact planar checker and the FCL capsule checker. All methods
/// are const and safe to call from several threads at once; none allocates except
/// `evaluate`, which may grow `out->hit_objects` on its first use.
class CollisionChecker {
 public:
  explicit CollisionChecker(Scene scene);
  virtual ~CollisionChecker() = default;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const Scene& scene() const { return scene_; }
  /// Inside the limits and touching nothing it must not touch.
  bool isValid(const Configuration& q) const;
  /// True when inside the arm's limits (those are part of validity).
  bool withinLimits(const Configuration& q) const;
  /// Geometry only: true when a forbidden contact exists (limits not considered).
  virtual bool collides(const Configuration& q) const = 0;
  /// Lower bounds on the object and self margins (exact for the exact checker).
  virtual Margins margins(const Configuration& q) const = 0;
  /// The margins up to per-component caps: each component is what `margins` reports when
  /// that is below its cap, and otherwise any value >= the cap (the cap itself, or the
  /// uncapped value). A sign question ("is the object margin negative?") is answered
  /// exactly with a cap of 0. Checkers skip the distances the caps make irrelevant; the
  /// default is the uncapped query.
  virtual Margins cappedMargins(const Configuration& q, const Margins& cap) const {
    static_cast<void>(cap);
    return margins(q);
  }
  /// Everything at once: validity, clearance and the hit list.
  virtual void evaluate(const Configuration& q, Evaluation* out) const = 0;
  /// How much deeper than `squeeze` this checker may let the tube press into the target
  /// without reporting it (0: judged on the exact tube).
  virtual double targetForgiveness() const { return 0.0; }
  /// A short name for reports ("exact", "fcl").
  virtual std::string name() const = 0;
  /// True when q's geometry means something in floating point: every length in
  /// [0, kGeometryReach x the arm's reach] and every |kappa| <= kGeometryCurvature. A
  /// configuration beyond is judged at once (outside the limits, no clearance: -inf),
  /// never measured: no geometry routine runs on it.
  bool geometryDefined(const Configuration& q) const;

  static constexpr double kGeometryReach = 1e3;
  static constexpr double kGeometryCurvature = 1e6;  ///< 1/m: a 1 micrometre radius

 protected:
  /// Fills `out` for a configuration without defined geometry; false when q has one.
  bool judgeWithoutGeometry(const Configuration& q, Evaluation* out) const;
  /// Backbone clearance each section needs from object k: its tube radius, or for the
  /// target the tube radius less squeeze. Indexed [object * sections + section].
  double required(int object, int section) const {
    return required_[static_cast<size_t>(object * sections_ + section)];
  }
  int sections() const { return sections_; }

 private:
  Scene scene_;
  int sections_;
  std::vector<double> required_;
};

using CollisionCheckerPtr = std::shared_ptr<const CollisionChecker>;

}  // namespace cgrasp
