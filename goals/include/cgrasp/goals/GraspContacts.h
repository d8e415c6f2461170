/// \file GraspContacts.h
/// Where a grasping configuration touches its target: the contact points, inward normals
/// and depths of every section's tube (backbone swept by the section's radius) against the
/// target's outline on the table plane (x, z). The input of the force-closure analysis
/// (ForceClosure.h).
///
/// The backbone is sampled densely (at most `sample_spacing` apart along each section,
/// both ends included). A sample is in contact when its tube comes within
/// `contact_tolerance` of the outline or penetrates it. Its contact point is the nearest
/// point of the outline and its normal the direction in which the arm pushes the object:
/// from the backbone point towards that nearest point (so a polygon vertex pressed by the
/// round tube gets the tube's normal, not an edge's), or, for a backbone point inside the
/// outline, the inward normal of the nearest edge. Consecutive samples of one section in
/// contact form an arc of contact; each arc is thinned to contacts about `contact_spacing`
/// apart along the outline, keeping both its ends, and to at most `max_arc_contacts`
/// spread evenly from end to end, so a long arc spans its whole extent without
/// outweighing a short one by sheer count.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"
#include "cgrasp/validity/Scene.h"

namespace cgrasp {

/// One contact between a section's tube and the target.
struct GraspContact {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   ///< on the outline, (x, z)
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();  ///< unit, into the object
  int section = 0;                                   ///< 0-based section index
  /// Tube radius less the signed distance of the backbone from the outline (negative
  /// outside): > 0 where the tube presses in, in [-contact_tolerance, 0] when just short.
  double depth = 0.0;
};

struct ContactOptions {
  double contact_tolerance = 2e-3;  ///< m: a tube this close to the outline touches it
  double sample_spacing = 2e-3;     ///< m: largest backbone step between samples
  double contact_spacing = 1e-2;    ///< m: about this far apart along an arc of contact
  /// rad: an arc also keeps a contact where the normal has turned this far since the last
  /// one kept (the tube rolling round a polygon vertex keeps one point, many normals).
  double normal_turn = 0.2;
  /// At most this many contacts per arc: a longer arc keeps this many, evenly spread
  /// from end to end. Keeps a long wrap from outweighing the other contacts by its count
  /// and bounds the hull's size (Qhull's time grows with it, docs/BENCHMARKS.md).
  int max_arc_contacts = 12;
};

/// The target's reference point and size for wrenches: the centre and radius of its
/// minimum enclosing circle (a circle's own centre and radius).
struct ObjectFrame {
  Eigen::Vector2d reference = Eigen::Vector2d::Zero();
  double radius = 0.0;
};
ObjectFrame objectFrame(const SceneObject& target);

/// Every contact of configuration `q` of `arm` with `target`, section by section from the
/// base, each arc of contact from its base end. Empty when nothing touches.
std::vector<GraspContact> graspContacts(const Arm& arm, const Configuration& q,
                                        const SceneObject& target,
                                        const ContactOptions& options = {});
/// The same with the target's frame (objectFrame) already known.
std::vector<GraspContact> graspContacts(const Arm& arm, const Configuration& q,
                                        const SceneObject& target, const ObjectFrame& frame,
                                        const ContactOptions& options = {});

}  // namespace cgrasp
