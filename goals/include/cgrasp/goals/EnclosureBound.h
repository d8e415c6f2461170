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
/// The bound samples the backbone coarsely (at most `coarse_step` apart, so every
/// backbone point is within half a step of a sample), collects the features within
/// that half step more of a sample, and finds the widest gap their directions leave on
/// the circle of directions. The true normals lie inside the collected set, so their
/// largest gap is at least as wide: when that gap is at least pi - enclosure_margin, no
/// contact set can be enclosing. A backbone that may run inside the outline, or
/// almost on it, leaves the nearest edge free or the normal to rounding: undecided.
#pragma once

#include "cgrasp/goals/GraspContacts.h"

namespace cgrasp {

struct EnclosureBoundOptions {
  double coarse_step = 6e-3;       ///< m: largest backbone step between samples
  double enclosure_margin = 1e-6;  ///< rad: as ForceClosureOptions::enclosure_margin
};

/// True when no contact set that graspContacts(arm, q, target, frame, contacts) can
/// report positively spans the plane with `enclosure_margin` to spare, so configuration
/// `q` is not force closure on `target`. False means undecided, not enclosing. `frame`
/// must be objectFrame(target): the bound takes its circle to hold the whole outline.
bool enclosureRuledOut(const Arm& arm, const Configuration& q, const SceneObject& target,
                       const ObjectFrame& frame, const ContactOptions& contacts,
                       const EnclosureBoundOptions& options = {});

}  // namespace cgrasp
