/// \file EnclosureBound.h
/// A cheap and sound proof that a grasping configuration cannot enclose its target, so
/// is not force closure (ForceClosure.h): the goal's ratings run it first and skip the
/// contact analysis where it decides.
///
/// Every contact normal graspContacts reports comes from a feature of the outline that
/// some backbone point passes within its tube radius plus the contact tolerance:
/// - the inward normal of an edge whose interior is nearest;
/// - a direction between the inward normals of a vertex's two edges, when the vertex is
///   nearest (the tube rolling round it);
/// - for a circle, the direction from the backbone point to the centre.
/// The bound collects the edges (circle directions) that the backbone may pass that near,
/// with a slack that covers every backbone point, and finds the widest gap their
/// directions leave on the circle of directions. The true normals lie inside the
/// collected set or between the two collected normals of a vertex's edges (a vertex is
/// never nearer than its edges), a stretch narrower than half a turn that cannot hold
/// the widest gap; so the true normals' largest gap is at least as wide, and when it is at
/// least pi - enclosure_margin no contact set can be enclosing.
///
/// Polygons: each section is cut into chords from which its arc strays at most
/// `chord_sagitta` (|kappa| h^2 / 8 for a piece of length h, so one chord for a straight
/// section), and an edge is collected when a chord passes within the reach plus that
/// sagitta of it: exact segment distances, a few per chord. Circles: the backbone is
/// sampled at most `coarse_step` apart, each sample standing for the points within half a
/// step of it. Undecided: a backbone that may run on or almost on the outline (the normal
/// there is a quotient of rounding errors), that crosses it, or whose base lies inside
/// (the nearest edge is then free: a connected backbone that starts outside gets inside
/// only by crossing, which the chords show); and an outline with a needle vertex (one
/// whose edges' normals are half a turn apart).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/goals/GraspContacts.h"

namespace cgrasp {

struct PlanarPose;

struct EnclosureBoundOptions {
  double coarse_step = 6e-3;       ///< m: circle targets: largest backbone step between samples
  double chord_sagitta = 1e-3;     ///< m: polygon targets: how far an arc may stray from its chord
  double enclosure_margin = 1e-6;  ///< rad: as ForceClosureOptions::enclosure_margin
};

/// The bound for one target, its outline's geometry prepared once. Immutable, so it can
/// serve several threads.
class EnclosureBound {
 public:
  /// `frame` must be objectFrame(target): the bound takes its circle to hold the whole
  /// outline. `contacts` are the options graspContacts will be called with.
  EnclosureBound(const SceneObject& target, const ObjectFrame& frame,
                 const ContactOptions& contacts = {}, const EnclosureBoundOptions& options = {});

  /// True when no contact set that graspContacts(arm, q, target, frame, contacts) can
  /// report positively spans the plane with `enclosure_margin` to spare, so `q` is not
  /// force closure on the target. False means undecided, not enclosing.
  bool ruledOut(const Arm& arm, const Configuration& q) const;

 private:
  /// Collects the directions to the centre that backbone points within `half_step` of
  /// `p` could touch in `arcs`; returns how much farther than that p is from the circle
  /// (0 when near), or -1 when undecided.
  double addCircle(const Eigen::Vector2d& p, double half_step, double reach,
                   std::vector<Eigen::Vector2d>* arcs) const;
  bool circleRuledOut(const Arm& arm, const Configuration& q, const PlanarPose* tips) const;
  bool polygonRuledOut(const Arm& arm, const Configuration& q, const PlanarPose* tips) const;

  ObjectFrame frame_;
  ContactOptions contacts_;
  EnclosureBoundOptions options_;
  bool circle_ = false;
  bool decidable_ = false;  // false: fewer than three vertices, or a needle vertex
  Eigen::Vector2d center_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
  std::vector<Eigen::Vector2d> vertices_;      // counter-clockwise (SceneObject::outline)
  std::vector<Eigen::Vector2d> edge_middles_;  // of vertex i to vertex i + 1
  std::vector<double> edge_half_lengths_;
  std::vector<double> normals_;            // inward normal of edge i, as an angle in [0, 2 pi)
  std::vector<std::size_t> normal_order_;  // the edges by their normal's angle
};

/// EnclosureBound(target, frame, contacts, options).ruledOut(arm, q), for one question.
bool enclosureRuledOut(const Arm& arm, const Configuration& q, const SceneObject& target,
                       const ObjectFrame& frame, const ContactOptions& contacts,
                       const EnclosureBoundOptions& options = {});

}  // namespace cgrasp
