/// \file LinkChain.h
/// A constant-curvature section as a chain of rigid links, the way the physics model
/// builds the arm: n equal chords per section, each a slide (its length) and a hinge (its
/// turn from the previous chord) about the table normal.
///
/// The chords are inscribed in the arc: section i's n chords each turn by
/// Delta_i = kappa_i s_i / n and are (s_i / n) sinc(Delta_i / 2) long, so the chain's
/// vertices lie exactly on the backbone and its section tips are the forward kinematics'
/// tips (CONVENTIONS.md §1) for every kappa, 0 included. The first chord of a section
/// turns by half of its own Delta from the previous section's tip tangent, plus the half
/// of the previous section's Delta that its last chord did not turn.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// Joint values of the link chain, base first: hinge[k] is link k's turn (rad) from the
/// previous link (from the base heading for k = 0), chord[k] its length (m).
struct LinkChainPose {
  std::vector<double> hinge;
  std::vector<double> chord;
};

/// The chain that inscribes `q`, with `links_per_section` (>= 2) links per section.
LinkChainPose linkChainPose(const Configuration& q, int links_per_section);

/// The configuration a chain's joint values stand for: each section's Delta is the mean
/// turn of its inner joints, its length the sum of its chords over sinc(Delta / 2). The
/// inverse of linkChainPose for a chain that inscribes an arc; for a chain bent by contact
/// the constant-curvature section nearest it in that sense.
Configuration configurationOfChain(const LinkChainPose& chain, int sections, int links_per_section);

/// Each section's shortest chord along the path (interpolated as CONVENTIONS.md §2 says,
/// sampled finely between waypoints): a link's rigid body may be no longer than this, or
/// it would reach past the next joint (past the tip, for the last link).
std::vector<double> shortestChords(const std::vector<Configuration>& path, int links_per_section);

/// The chain's vertices (x, z): the base, then the end of every link.
std::vector<Eigen::Vector2d> chainVertices(const LinkChainPose& chain);

}  // namespace cgrasp
