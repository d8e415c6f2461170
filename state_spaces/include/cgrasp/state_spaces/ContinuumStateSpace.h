/// \file ContinuumStateSpace.h
/// An OMPL state space over a continuum arm's section curvatures and lengths
/// (and twists, for a spatial arm).
///
/// Coordinates are scaled so that the space's Euclidean metric tracks physical motion
/// of the backbone. Stored coordinate j is w_j * q_j, where q_j is a physical variable
/// (kappa_i in 1/m, s_i in m, phi_i in rad) and w_j is the arm-wide bound on how far
/// any backbone point moves per unit change of q_j (MotionBounds.h: s^2/2 + s L for
/// kappa, 1 + |kappa| L for length, s + L for phi). Stored coordinates are then metres,
/// and for any two states the L1 norm of their difference bounds the displacement of
/// every backbone point along the interpolated motion; the Euclidean distance reported
/// is within a factor sqrt(dim) of that bound. Raw (kappa, s) coordinates would mix
/// 1/m with m and let the curvature of a short tip section dominate.
///
/// Because the class is a RealVectorStateSpace, OMPL's samplers, projections, informed
/// samplers and every stock planner work unchanged; interpolation is linear in the
/// stored coordinates and therefore exactly the componentwise interpolation of
/// CONVENTIONS.md §2. Spatial arms wrap phi to the shortest angle in distance and
/// interpolate.
#pragma once

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>
#include <vector>

#include "cgrasp/kinematics/Arm.h"
#include "cgrasp/kinematics/Configuration.h"

namespace cgrasp {

/// OMPL state space of an N-section continuum arm; bounds are the arm's ranges.
class ContinuumStateSpace : public ompl::base::RealVectorStateSpace {
 public:
  using StateType = ompl::base::RealVectorStateSpace::StateType;

  explicit ContinuumStateSpace(const Arm& arm);

  const Arm& arm() const { return arm_; }
  int sectionCount() const { return arm_.sectionCount(); }

  /// Physical accessors (1/m, m, rad) of section i (0-based).
  double kappa(const ompl::base::State* state, int i) const;
  double length(const ompl::base::State* state, int i) const;
  double phi(const ompl::base::State* state, int i) const;
  void setKappa(ompl::base::State* state, int i, double value) const;
  void setLength(ompl::base::State* state, int i, double value) const;
  void setPhi(ompl::base::State* state, int i, double value) const;

  /// The physical configuration a state stands for, and back.
  Configuration configuration(const ompl::base::State* state) const;
  void setConfiguration(ompl::base::State* state, const Configuration& q) const;

  /// Index of each variable among the stored coordinates, and its scale w_j.
  unsigned int kappaIndex(int i) const { return static_cast<unsigned>(i) * stride_; }
  unsigned int lengthIndex(int i) const { return static_cast<unsigned>(i) * stride_ + 1; }
  unsigned int phiIndex(int i) const { return static_cast<unsigned>(i) * stride_ + 2; }
  double scale(unsigned int coordinate) const { return scale_[coordinate]; }

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  void enforceBounds(ompl::base::State* state) const override;
  /// Default projection: the arm's tip position in the table plane (x, z), or (x, y, z)
  /// for a spatial arm; it is what KPIECE-like planners should spread over.
  void registerProjections() override;
  void printState(const ompl::base::State* state, std::ostream& out) const override;

 private:
  double wrappedPhiDelta(const double* a, const double* b, int i) const;

  Arm arm_;
  unsigned int stride_;
  std::vector<double> scale_;
};

using ContinuumStateSpacePtr = std::shared_ptr<ContinuumStateSpace>;

/// Projects a continuum state onto the arm tip's position (planar: x, z).
class TipPositionProjection : public ompl::base::ProjectionEvaluator {
 public:
  explicit TipPositionProjection(const ContinuumStateSpace* space);
  unsigned int getDimension() const override;
  void project(const ompl::base::State* state,
               Eigen::Ref<Eigen::VectorXd> projection) const override;
  void defaultCellSizes() override;

 private:
  const ContinuumStateSpace* space_;
};

}  // namespace cgrasp
