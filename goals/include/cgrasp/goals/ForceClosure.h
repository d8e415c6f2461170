/// \file ForceClosure.h
/// Force closure and grasp quality of a grasping configuration: the Ferrari-Canny L1
/// measure (C. Ferrari and J. Canny, "Planning optimal grasps", ICRA 1992) in the plane
/// of the table, with Coulomb friction cones linearised by their two edges (R. M. Murray,
/// Z. Li and S. S. Sastry, "A Mathematical Introduction to Robotic Manipulation", CRC
/// 1994, Sec. 5.2-5.3: in the plane a friction cone is exactly the cone of its two edges).
///
/// Each contact (GraspContacts.h) of inward normal n, tangent t and point c contributes
/// the wrenches of its cone edges f = n +- mu t (unit normal component):
///   w = (f_x, f_z, ((c - o) x f) / rho),
/// about the object's reference point o (centre of its minimum enclosing circle) with
/// torque divided by that circle's radius rho, so torque and force are commensurate and
/// the measure does not change with the choice of units. The grasp is force closure in the
/// plane iff the origin lies strictly inside the convex hull of all these wrenches (Qhull,
/// reentrant: one Qhull state per call, so evaluation is thread-safe), and epsilon is the
/// distance from the origin to the hull's nearest facet: the largest disturbing wrench,
/// in every direction, that contact forces of unit total normal magnitude can resist.
///
/// A lift needs more than planar closure (docs/GRASPING.md, "Force closure"):
/// - without friction nothing carries the object's weight, which acts out of the plane,
///   so mu = 0 is never force closure here;
/// - the grip comes from squeezing the wrapped section, and a squeeze whose contact
///   normals do not positively span the plane pushes the object out of the wrap's open
///   side before friction can act (physics: a 123-degree wrap of a cylinder with mu 0.8
///   squeezed the object out, a 192-degree wrap lifted it). So force closure also asks
///   for enclosure: the largest gap between consecutive normal directions below pi.
/// The grip force's size against the weight depends on the arm's stiffness and is left to
/// the physics simulation.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/goals/GraspContacts.h"

namespace cgrasp {

struct ForceClosureOptions {
  ContactOptions contacts;
  /// Enclosure: the largest gap between consecutive normal directions must be below
  /// pi - enclosure_margin (rad), so that exactly opposite normals do not count.
  double enclosure_margin = 1e-6;
  /// Epsilon at or below this counts as the origin on the boundary (not closure).
  double epsilon_floor = 1e-9;
  /// Compute epsilon only where the decision needs it (mu > 0 and enclosure); elsewhere
  /// it is reported 0. Saves the hull for grasps that cannot be force closure anyway
  /// (the planning problem's goal rates its candidates this way).
  bool epsilon_only_if_needed = false;
};

/// What evaluateGrasp finds.
struct GraspQuality {
  /// The decision: planar Ferrari-Canny epsilon > 0, friction > 0 and enclosure.
  bool force_closure = false;
  double quality = 0.0;  ///< epsilon when force_closure, else 0
  /// The planar L1 measure alone (0 when the origin is not inside, or not computed:
  /// ForceClosureOptions::epsilon_only_if_needed).
  double epsilon = 0.0;
  bool enclosure = false;      ///< the contact normals alone positively span the plane
  double contact_arc = 0.0;    ///< rad: angular extent of the contact normals' directions
  double max_depth = 0.0;      ///< m: deepest press of a tube into the outline
  bool within_squeeze = true;  ///< max_depth <= squeeze + contact tolerance
  std::vector<GraspContact> contacts;
};

/// The cone-edge wrenches of `contacts` with friction coefficient `mu` (one wrench per
/// contact when mu = 0), about `frame` (torque over its radius).
std::vector<Eigen::Vector3d> contactWrenches(const std::vector<GraspContact>& contacts, double mu,
                                             const ObjectFrame& frame);

/// The Ferrari-Canny L1 epsilon of a wrench set: the distance from the origin to the
/// nearest facet of their convex hull when the origin is strictly inside, else 0 (also for
/// fewer than 4 affinely independent wrenches, a flat hull, or any Qhull failure; Qhull
/// prints nothing).
double ferrariCannyEpsilon(const std::vector<Eigen::Vector3d>& wrenches,
                           double epsilon_floor = 1e-9);

/// Largest angular gap (rad, in (0, 2 pi]) between consecutive directions of the contact
/// normals, going round the circle; 2 pi for no contacts.
double largestNormalGap(const std::vector<GraspContact>& contacts);

/// The whole analysis for given contacts on an object of friction `mu`.
GraspQuality evaluateContacts(std::vector<GraspContact> contacts, double mu,
                              const ObjectFrame& frame, const ForceClosureOptions& options = {});

/// The whole analysis of configuration `q` of `arm` grasping `target` (its friction):
/// contacts, wrench space, epsilon, enclosure and the decision above. `squeeze` is how
/// far the tube may press in (only checked: within_squeeze). Cheap: tens of microseconds
/// for the OctArm (docs/BENCHMARKS.md).
GraspQuality evaluateGrasp(const Arm& arm, const Configuration& q, const SceneObject& target,
                           double squeeze, const ForceClosureOptions& options = {});

}  // namespace cgrasp
